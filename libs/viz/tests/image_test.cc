// The Image type, PNG output and tiling.
#include "motid/viz/image.h"

#include <gtest/gtest.h>

#include "motid/core/error.h"
#include "test_util.h"

namespace motid {
namespace {

TEST(Image, PngRoundTripIsExact) {
  Image image(7, 5, {10, 20, 30});
  image.set_pixel(6, 4, {255, 0, 128});
  image.set_pixel(0, 0, {1, 2, 3});
  const auto path = testing::ScratchFolder() / "small.png";
  WritePng(path.string(), image);
  const Image back = testing::ReadBack(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(Image, WritePngRejectsEmptyAndMalformedImages) {
  const std::string path = (testing::ScratchFolder() / "bad.png").string();
  EXPECT_THROW(WritePng(path, Image()), Error);
  Image broken(4, 4);
  broken.rgb.pop_back();
  EXPECT_THROW(WritePng(path, broken), Error);
}

TEST(Image, TilesAreCentredInCellsOfTheLargestSize) {
  const Image big(10, 6, {255, 0, 0}), small(4, 2, {0, 0, 255});
  const Image grid = TileImages({big, small, small}, 2, {0, 255, 0});
  EXPECT_EQ(grid.width, 20);
  EXPECT_EQ(grid.height, 12);
  EXPECT_EQ(grid.pixel(0, 0), (Color{255, 0, 0}));
  EXPECT_EQ(grid.pixel(10, 0), (Color{0, 255, 0}));  // border of the second cell
  EXPECT_EQ(grid.pixel(13, 2), (Color{0, 0, 255}));  // the small image, centred
  EXPECT_EQ(grid.pixel(15, 9), (Color{0, 255, 0}));  // the empty fourth cell
  EXPECT_EQ(TileImages({big}, 0).width, 10);         // columns clamped to at least 1
  EXPECT_TRUE(TileImages({}, 2).empty());
}

}  // namespace
}  // namespace motid
