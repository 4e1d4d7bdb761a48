#include "motid/viz/video.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string_view>
#include <system_error>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/core/temporary_files.h"

namespace motid {

namespace fs = std::filesystem;

std::string_view VideoFormatName(VideoFormat format) {
  switch (format) {
    case VideoFormat::kMp4:
      return "MP4 (mp4v)";
    case VideoFormat::kAvi:
      return "AVI (MJPG)";
    case VideoFormat::kImageSequence:
      return "PNG image sequence";
  }
  return "unknown";
}

struct VideoWriter::Impl {
  VideoFormat format = VideoFormat::kImageSequence;
  std::string output_path;
  fs::path temporary;  // the video while it is being written
  std::string backend;
  cv::VideoWriter writer;
  int width = 0, height = 0;
  double fps = 30.0;
  int frames = 0;
  bool closed = false;

  // Opens a video container at a temporary name; false if no backend accepts it.
  bool OpenVideo(const fs::path& path, int fourcc) {
    temporary = TemporarySibling(path);
    RegisterTemporaryFile(temporary);  // removed on SIGINT/SIGTERM until it is renamed
    // FFmpeg first; the built-in Motion-JPEG writer as the last resort for AVI. GStreamer is left
    // out: its pipelines vary between installations.
    std::vector<int> backends = {cv::CAP_FFMPEG};
    if (fourcc == cv::VideoWriter::fourcc('M', 'J', 'P', 'G'))
      backends.push_back(cv::CAP_OPENCV_MJPEG);
    for (const int api : backends) {
      try {
        if (writer.open(temporary.string(), api, fourcc, fps, cv::Size(width, height), true) &&
            writer.isOpened()) {
          backend = writer.getBackendName();
          output_path = path.string();
          return true;
        }
      } catch (const cv::Exception&) {
        // an unavailable backend: try the next one
      }
      writer.release();
    }
    std::error_code ignored;
    fs::remove(temporary, ignored);
    UnregisterTemporaryFile(temporary);
    temporary.clear();
    return false;
  }

  bool OpenSequence(const fs::path& folder) {
    std::error_code error;
    fs::create_directories(folder, error);
    if (error || !fs::is_directory(folder)) return false;
    output_path = folder.string();
    backend = "PNG";
    return true;
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height,
                         const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (path.empty()) throw Error("VideoWriter: empty output path");
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw Error(path + ": the frame size " + std::to_string(width) + " x " +
                std::to_string(height) + " px is outside [1, 16384]");
  if (!(options.fps > 0.0) || !std::isfinite(options.fps))
    throw Error(path + ": fps must be positive and finite");
  if (options.formats.empty()) throw Error(path + ": no video formats to try");
  impl_->width = width;
  impl_->height = height;
  impl_->fps = options.fps;
  const fs::path base(path);
  const fs::path folder = base.has_parent_path() ? base.parent_path() : fs::path(".");
  std::string tried;
  for (const VideoFormat format : options.formats) {
    bool opened = false;
    if (format == VideoFormat::kImageSequence) {
      fs::path frames = base;
      frames.replace_extension();
      frames += "_frames";
      opened = impl_->OpenSequence(frames);
    } else if (fs::is_directory(folder)) {
      fs::path file = base;
      const bool mp4 = format == VideoFormat::kMp4;
      file.replace_extension(mp4 ? ".mp4" : ".avi");
      opened = impl_->OpenVideo(file, mp4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                          : cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
    }
    if (opened) {
      impl_->format = format;
      return;
    }
    tried += (tried.empty() ? "" : ", ") + std::string(VideoFormatName(format));
  }
  throw Error(path + ": cannot open any video output (tried " + tried + ")");
}

VideoWriter::~VideoWriter() {
  if (!impl_) return;
  try {
    Close();
  } catch (const std::exception&) {
    // a destructor must not throw; Close() reports errors to callers who ask
  }
}

VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    if (impl_) {
      try {
        Close();
      } catch (const std::exception&) {
        // as in the destructor
      }
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void VideoWriter::Write(const Image& frame) {
  Impl& v = *impl_;
  if (v.closed) throw Error(v.output_path + ": frame written after Close()");
  if (frame.width != v.width || frame.height != v.height ||
      frame.rgb.size() != 3 * static_cast<std::size_t>(frame.width) * frame.height)
    throw Error(v.output_path + ": frame " + std::to_string(v.frames) + " is " +
                std::to_string(frame.width) + " x " + std::to_string(frame.height) +
                " px, the video " + std::to_string(v.width) + " x " + std::to_string(v.height));
  if (v.format == VideoFormat::kImageSequence) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d.png", v.frames);
    WritePng((fs::path(v.output_path) / name).string(), frame);
  } else {
    const cv::Mat rgb(frame.height, frame.width, CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    v.writer.write(bgr);
  }
  ++v.frames;
}

void VideoWriter::Close() {
  Impl& v = *impl_;
  if (v.closed) return;
  v.closed = true;
  if (v.format == VideoFormat::kImageSequence) return;
  v.writer.release();
  try {
    ReplaceFile(v.temporary, v.output_path);
  } catch (...) {
    UnregisterTemporaryFile(v.temporary);
    throw;
  }
  UnregisterTemporaryFile(v.temporary);
}

VideoFormat VideoWriter::format() const { return impl_->format; }
const std::string& VideoWriter::output_path() const { return impl_->output_path; }
int VideoWriter::frames_written() const { return impl_->frames; }

std::string VideoWriter::Describe() const {
  std::ostringstream s;
  s << VideoFormatName(impl_->format)
    << (impl_->format == VideoFormat::kImageSequence ? " in " : " video ") << impl_->output_path
    << " (" << impl_->backend << "): " << impl_->frames << " frames at " << impl_->fps << " fps";
  return s.str();
}

}  // namespace motid
