// Video output: reopen what was written and count its frames.
#include "motid/viz/video.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "motid/core/error.h"
#include "test_util.h"

namespace motid {
namespace {

using testing::ScratchFolder;

constexpr int kWidth = 160, kHeight = 120, kFrames = 12;

Image Frame(int k) {
  Image image(kWidth, kHeight, {static_cast<std::uint8_t>(20 * k), 90, 200});
  for (int x = 0; x < kWidth; ++x) image.set_pixel(x, kHeight / 2, kColorBlack);
  return image;
}

int CountVideoFrames(const std::string& path, cv::Size* size) {
  cv::VideoCapture capture(path);
  if (!capture.isOpened()) return -1;
  int n = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    *size = frame.size();
    ++n;
  }
  return n;
}

void WriteFrames(VideoWriter* writer) {
  for (int k = 0; k < kFrames; ++k) writer->Write(Frame(k));
  writer->Close();
}

class VideoFormats : public ::testing::TestWithParam<VideoFormat> {};

TEST_P(VideoFormats, WrittenFileReopensWithEveryFrame) {
  const std::filesystem::path folder = ScratchFolder();
  const std::string path = (folder / "motion.mp4").string();
  VideoOptions options;
  options.fps = 25.0;
  options.formats = {GetParam()};
  std::unique_ptr<VideoWriter> writer;
  try {
    writer = std::make_unique<VideoWriter>(path, kWidth, kHeight, options);
  } catch (const Error& e) {
    GTEST_SKIP() << "this OpenCV cannot write " << VideoFormatName(GetParam()) << ": " << e.what();
  }
  EXPECT_EQ(writer->format(), GetParam());
  WriteFrames(writer.get());
  EXPECT_EQ(writer->frames_written(), kFrames);
  std::cout << writer->Describe() << "\n";

  if (GetParam() == VideoFormat::kImageSequence) {
    EXPECT_EQ(writer->output_path(), (folder / "motion_frames").string());
    for (int k = 0; k < kFrames; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04d.png", k);
      const cv::Mat frame = cv::imread((folder / "motion_frames" / name).string());
      ASSERT_FALSE(frame.empty()) << name;
      EXPECT_EQ(frame.cols, kWidth);
      EXPECT_EQ(frame.rows, kHeight);
    }
  } else {
    const char* extension = GetParam() == VideoFormat::kMp4 ? ".mp4" : ".avi";
    EXPECT_EQ(writer->output_path(), (folder / (std::string("motion") + extension)).string());
    cv::Size size;
    EXPECT_EQ(CountVideoFrames(writer->output_path(), &size), kFrames);
    EXPECT_EQ(size, cv::Size(kWidth, kHeight));
  }
  // Only the output is left in the folder: the temporary video was renamed.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 1);
}

INSTANTIATE_TEST_SUITE_P(Video, VideoFormats,
                         ::testing::Values(VideoFormat::kMp4, VideoFormat::kAvi,
                                           VideoFormat::kImageSequence),
                         [](const ::testing::TestParamInfo<VideoFormat>& info) {
                           switch (info.param) {
                             case VideoFormat::kMp4:
                               return std::string("Mp4");
                             case VideoFormat::kAvi:
                               return std::string("Avi");
                             default:
                               return std::string("ImageSequence");
                           }
                         });

TEST(Video, DefaultOrderPrefersARealVideo) {
  const std::filesystem::path folder = ScratchFolder();
  VideoWriter writer((folder / "clip").string(), kWidth, kHeight);
  std::cout << writer.Describe() << "\n";
  EXPECT_NE(writer.format(), VideoFormat::kImageSequence);
  WriteFrames(&writer);
  cv::Size size;
  EXPECT_EQ(CountVideoFrames(writer.output_path(), &size), kFrames);
}

TEST(Video, FallsBackToAnImageSequenceWhenNoVideoOpens) {
  // The folder of a video must exist; an image sequence creates its own.
  const std::filesystem::path missing = ScratchFolder() / "new" / "clip.mp4";
  VideoWriter writer(missing.string(), kWidth, kHeight);
  EXPECT_EQ(writer.format(), VideoFormat::kImageSequence);
  WriteFrames(&writer);
  EXPECT_TRUE(std::filesystem::exists(missing.parent_path() / "clip_frames" / "frame_0011.png"));
  EXPECT_NE(writer.Describe().find("PNG image sequence"), std::string::npos);
}

TEST(Video, RejectsFramesOfAnotherSizeAndWritesAfterClose) {
  const std::filesystem::path folder = ScratchFolder();
  VideoWriter writer((folder / "clip.avi").string(), kWidth, kHeight);
  EXPECT_THROW(writer.Write(Image(kWidth + 1, kHeight)), Error);
  writer.Write(Frame(0));
  writer.Close();
  EXPECT_THROW(writer.Write(Frame(1)), Error);
  EXPECT_THROW(VideoWriter((folder / "x.mp4").string(), 0, kHeight), Error);
  VideoOptions none;
  none.formats.clear();
  EXPECT_THROW(VideoWriter((folder / "y.mp4").string(), kWidth, kHeight, none), Error);
}

}  // namespace
}  // namespace motid
