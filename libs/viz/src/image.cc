#include "motid/viz/image.h"

#include <algorithm>
#include <cstring>
#include <string_view>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"

namespace motid {

Image::Image(int width, int height, Color fill)
    : width(std::max(0, width)), height(std::max(0, height)) {
  rgb.resize(3 * static_cast<std::size_t>(this->width) * this->height);
  for (std::size_t k = 0; k < rgb.size(); k += 3) {
    rgb[k] = fill.r;
    rgb[k + 1] = fill.g;
    rgb[k + 2] = fill.b;
  }
}

void WritePng(const std::string& path, const Image& image) {
  if (image.empty()) throw Error(path + ": cannot write an empty image");
  if (image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height)
    throw Error(path + ": image of " + std::to_string(image.width) + " x " +
                std::to_string(image.height) + " px holds " + std::to_string(image.rgb.size()) +
                " bytes, not 3 per pixel");
  // OpenCV encodes BGR; the const_cast only wraps the pixels for the colour conversion.
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", bgr, bytes)) throw Error(path + ": PNG encoding failed");
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image TileImages(const std::vector<Image>& images, int columns, Color background) {
  if (images.empty()) return Image();
  columns = std::max(1, std::min(columns, static_cast<int>(images.size())));
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  int cell_w = 0, cell_h = 0;
  for (const Image& im : images) {
    cell_w = std::max(cell_w, im.width);
    cell_h = std::max(cell_h, im.height);
  }
  Image out(columns * cell_w, rows * cell_h, background);
  for (std::size_t k = 0; k < images.size(); ++k) {
    const Image& im = images[k];
    const int x0 = static_cast<int>(k % columns) * cell_w + (cell_w - im.width) / 2;
    const int y0 = static_cast<int>(k / columns) * cell_h + (cell_h - im.height) / 2;
    for (int y = 0; y < im.height; ++y)
      std::memcpy(&out.rgb[3 * (static_cast<std::size_t>(y0 + y) * out.width + x0)],
                  &im.rgb[3 * static_cast<std::size_t>(y) * im.width],
                  3 * static_cast<std::size_t>(im.width));
  }
  return out;
}

}  // namespace motid
