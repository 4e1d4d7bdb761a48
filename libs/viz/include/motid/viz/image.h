// A small RGB raster image type, and PNG output.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motid/viz/color.h"

namespace motid {

/// An axis-aligned rectangle in image coordinates [px]: x to the right, y downwards, (0, 0) at the
/// top-left corner of the top-left pixel (so pixel (i, j) covers [i, i+1) x [j, j+1)).
struct PixelBox {
  double left = 0.0;
  double top = 0.0;
  double right = 0.0;
  double bottom = 0.0;

  double width() const { return right - left; }
  double height() const { return bottom - top; }
  bool empty() const { return !(right > left && bottom > top); }
  bool Contains(double x, double y) const {
    return x >= left && x <= right && y >= top && y <= bottom;
  }
};

/// An 8-bit RGB image, row-major with the top row first: pixel (x, y) occupies bytes
/// rgb[3 (y width + x) + {0, 1, 2}] = (r, g, b).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  /// A `width` x `height` image [px] filled with `fill`; sizes must be >= 0.
  Image(int width, int height, Color fill = kColorWhite);

  bool empty() const { return width <= 0 || height <= 0; }
  /// The colour of pixel (x, y), 0 <= x < width, 0 <= y < height.
  Color pixel(int x, int y) const {
    const std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  void set_pixel(int x, int y, Color c) {
    std::uint8_t* p = &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
};

/// Writes `image` as a PNG file. The file is replaced atomically: it is written to a temporary
/// file in the same folder and renamed over `path`, so readers never see a partial picture.
/// Throws motid::Error naming `path` for an empty image or when the file cannot be written.
void WritePng(const std::string& path, const Image& image);

/// Places `images` in a grid of `columns` columns (clamped to [1, images.size()]), row by row.
/// Each cell is as large as the largest image; smaller images are centred in their cells. The rest
/// is `background`.
Image TileImages(const std::vector<Image>& images, int columns, Color background = kColorWhite);

}  // namespace motid
