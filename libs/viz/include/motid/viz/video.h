// Video output of rendered frames, with fallbacks for what the installed codecs can write.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "motid/viz/image.h"

namespace motid {

enum class VideoFormat {
  kMp4,            ///< MPEG-4 part 2 ('mp4v') in an .mp4 file
  kAvi,            ///< Motion JPEG ('MJPG') in an .avi file
  kImageSequence,  ///< PNG files frame_0000.png, frame_0001.png, ... in a folder
};

/// "MP4 (mp4v)", "AVI (MJPG)" or "PNG image sequence".
std::string_view VideoFormatName(VideoFormat format);

struct VideoOptions {
  double fps = 30.0;  ///< frames per second, > 0
  /// Formats tried in order until one opens; an image sequence always opens if its folder can be
  /// created.
  std::vector<VideoFormat> formats = {VideoFormat::kMp4, VideoFormat::kAvi,
                                      VideoFormat::kImageSequence};
};

/// Writes frames of one size to the first format of VideoOptions::formats that can be opened.
/// For a video, `path` gets the extension of the format (.mp4 or .avi, replacing any other); the
/// file is written under a temporary name in the same folder and renamed to the final path by
/// Close(). For an image sequence, the frames go to the folder `path` without extension plus
/// "_frames" (created if missing), each PNG written atomically. A moved-from writer may only be
/// destroyed or assigned to.
class VideoWriter {
 public:
  /// @param width, height  frame size [px], 1 - 16384.
  /// Throws motid::Error naming `path` if no format can be opened or the options are invalid.
  VideoWriter(const std::string& path, int width, int height, const VideoOptions& options = {});
  /// Closes the output (see Close()); errors are swallowed here.
  ~VideoWriter();
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends a frame of the size given at construction. Throws motid::Error for another size or
  /// after Close().
  void Write(const Image& frame);
  /// Finishes the file and moves it to output_path(). Further calls do nothing. Throws
  /// motid::Error naming the path if the file cannot be finished.
  void Close();

  VideoFormat format() const;
  /// The video file, or the folder of the image sequence.
  const std::string& output_path() const;
  int frames_written() const;
  /// E.g. "MP4 (mp4v) video out/motion.mp4 (FFMPEG): 120 frames at 30 fps".
  std::string Describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace motid
