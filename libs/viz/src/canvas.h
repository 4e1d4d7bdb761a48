// An OpenCV raster that is drawn at a multiple of its final resolution and averaged down, for
// smooth lines and text. Private to motid_viz: the only place besides the .cc files that sees
// OpenCV.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "motid/viz/color.h"
#include "motid/viz/image.h"

namespace motid::internal {

using Vec2 = Eigen::Vector2d;

/// Size of a text line: width and the extents above and below the baseline [px].
struct TextSize {
  double width = 0.0;
  double ascent = 0.0;
  double descent = 0.0;
  double height() const { return ascent + descent; }
};

/// All coordinates and sizes are in final-image pixels (PixelBox convention); the canvas scales
/// them by its supersample factor.
class Canvas {
 public:
  Canvas(int width, int height, Color background, int supersample);

  int width() const { return width_; }
  int height() const { return height_; }

  /// Restricts drawing to `box` (clamped to the image) until ClearClip().
  void SetClip(const PixelBox& box);
  void ClearClip();

  void Line(const Vec2& a, const Vec2& b, Color color, double width);
  /// A dashed segment whose pattern starts `phase` [px] into a period of dash + gap.
  void DashedLine(const Vec2& a, const Vec2& b, Color color, double width, double dash, double gap,
                  double phase);
  /// A polyline; dashed ones continue their pattern across vertices.
  void Polyline(const std::vector<Vec2>& points, Color color, double width, bool dashed);
  void FillCircle(const Vec2& centre, double radius, Color color);
  void Circle(const Vec2& centre, double radius, Color color, double width);
  void FillRect(const PixelBox& box, Color color);
  void StrokeRect(const PixelBox& box, Color color, double width);

  /// Text (FONT_HERSHEY_SIMPLEX) with the left end of its baseline at `origin`.
  void Text(const std::string& text, const Vec2& origin, double scale, Color color,
            double thickness);
  /// Text turned 90 degrees counter-clockwise (read bottom to top), centred at `centre`.
  void TextVertical(const std::string& text, const Vec2& centre, double scale, Color color,
                    double thickness);
  static TextSize MeasureText(const std::string& text, double scale, double thickness);

  /// The picture at its final size (area-averaged from the drawing resolution).
  Image ToImage() const;

 private:
  int Device(double length) const;
  cv::Point DevicePoint(const Vec2& p) const;  // fixed point with kShift bits, clip-relative
  cv::Mat Target();
  // Clips segment a-b to the clip box grown by `pad`; false if nothing is left.
  bool ClipSegment(Vec2* a, Vec2* b, double pad) const;

  int width_, height_, ss_;
  cv::Mat mat_;        // RGB, ss_ times the final size
  cv::Rect clip_;      // device pixels
  PixelBox clip_box_;  // final pixels
};

}  // namespace motid::internal
