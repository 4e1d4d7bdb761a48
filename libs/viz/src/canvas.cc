#include "canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

namespace motid::internal {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of OpenCV's fixed-point drawing coordinates
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar ToScalar(Color c) { return cv::Scalar(c.r, c.g, c.b); }

}  // namespace

Canvas::Canvas(int width, int height, Color background, int supersample)
    : width_(width),
      height_(height),
      ss_(supersample),
      mat_(height * supersample, width * supersample, CV_8UC3, ToScalar(background)) {
  ClearClip();
}

void Canvas::SetClip(const PixelBox& box) {
  const int x0 = std::clamp(static_cast<int>(std::floor(box.left * ss_)), 0, mat_.cols);
  const int y0 = std::clamp(static_cast<int>(std::floor(box.top * ss_)), 0, mat_.rows);
  const int x1 = std::clamp(static_cast<int>(std::ceil(box.right * ss_)), x0, mat_.cols);
  const int y1 = std::clamp(static_cast<int>(std::ceil(box.bottom * ss_)), y0, mat_.rows);
  clip_ = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  clip_box_ = {static_cast<double>(x0) / ss_, static_cast<double>(y0) / ss_,
               static_cast<double>(x1) / ss_, static_cast<double>(y1) / ss_};
}

void Canvas::ClearClip() {
  SetClip({0.0, 0.0, static_cast<double>(width_), static_cast<double>(height_)});
}

int Canvas::Device(double length) const {
  return std::max(1, static_cast<int>(std::lround(length * ss_)));
}

cv::Point Canvas::DevicePoint(const Vec2& p) const {
  // A final-image coordinate u covers device coordinate u ss; OpenCV puts integer coordinates at
  // pixel centres, hence the half-pixel offset.
  const double scale = 1 << kShift;
  return cv::Point(static_cast<int>(std::lround((p.x() * ss_ - 0.5 - clip_.x) * scale)),
                   static_cast<int>(std::lround((p.y() * ss_ - 0.5 - clip_.y) * scale)));
}

cv::Mat Canvas::Target() { return mat_(clip_); }

bool Canvas::ClipSegment(Vec2* a, Vec2* b, double pad) const {
  // Liang-Barsky against the padded clip box; keeps the fixed-point coordinates in range.
  const double x0 = clip_box_.left - pad, x1 = clip_box_.right + pad;
  const double y0 = clip_box_.top - pad, y1 = clip_box_.bottom + pad;
  const Vec2 d = *b - *a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a->x() - x0, x1 - a->x(), a->y() - y0, y1 - a->y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const Vec2 start = *a;
  *a = start + t0 * d;
  *b = start + t1 * d;
  return true;
}

void Canvas::Line(const Vec2& a, const Vec2& b, Color color, double width) {
  if (!a.allFinite() || !b.allFinite()) return;
  Vec2 p = a, q = b;
  if (!ClipSegment(&p, &q, width + 2.0)) return;
  cv::Mat target = Target();
  cv::line(target, DevicePoint(p), DevicePoint(q), ToScalar(color), Device(width), cv::LINE_AA,
           kShift);
}

void Canvas::DashedLine(const Vec2& a, const Vec2& b, Color color, double width, double dash,
                        double gap, double phase) {
  const double length = (b - a).norm();
  if (!(length > 0.0) || !std::isfinite(length)) return;
  const double period = dash + gap;
  const Vec2 dir = (b - a) / length;
  // Start of the dash that contains (or precedes) the segment start.
  double s = -std::fmod(std::max(phase, 0.0), period);
  for (; s < length; s += period) {
    const double s0 = std::max(s, 0.0), s1 = std::min(s + dash, length);
    if (s1 > s0) Line(a + s0 * dir, a + s1 * dir, color, width);
  }
}

void Canvas::Polyline(const std::vector<Vec2>& points, Color color, double width, bool dashed) {
  double phase = 0.0;
  const double dash = 3.0 * width + 4.0, gap = 2.0 * width + 3.0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (dashed) {
      DashedLine(points[k - 1], points[k], color, width, dash, gap, phase);
      phase += (points[k] - points[k - 1]).norm();
    } else {
      Line(points[k - 1], points[k], color, width);
    }
  }
}

void Canvas::FillCircle(const Vec2& centre, double radius, Color color) {
  if (!centre.allFinite() || !(radius > 0.0)) return;
  if (centre.x() < clip_box_.left - radius || centre.x() > clip_box_.right + radius ||
      centre.y() < clip_box_.top - radius || centre.y() > clip_box_.bottom + radius)
    return;
  cv::Mat target = Target();
  const int r = static_cast<int>(std::lround(radius * ss_ * (1 << kShift)));
  cv::circle(target, DevicePoint(centre), r, ToScalar(color), cv::FILLED, cv::LINE_AA, kShift);
}

void Canvas::Circle(const Vec2& centre, double radius, Color color, double width) {
  if (!centre.allFinite() || !(radius > 0.0)) return;
  if (centre.x() < clip_box_.left - radius - width ||
      centre.x() > clip_box_.right + radius + width ||
      centre.y() < clip_box_.top - radius - width || centre.y() > clip_box_.bottom + radius + width)
    return;
  cv::Mat target = Target();
  const int r = static_cast<int>(std::lround(radius * ss_ * (1 << kShift)));
  cv::circle(target, DevicePoint(centre), r, ToScalar(color), Device(width), cv::LINE_AA, kShift);
}

void Canvas::FillRect(const PixelBox& box, Color color) {
  const int x0 =
      std::clamp(static_cast<int>(std::lround(box.left * ss_)), clip_.x, clip_.x + clip_.width);
  const int y0 =
      std::clamp(static_cast<int>(std::lround(box.top * ss_)), clip_.y, clip_.y + clip_.height);
  const int x1 =
      std::clamp(static_cast<int>(std::lround(box.right * ss_)), x0, clip_.x + clip_.width);
  const int y1 =
      std::clamp(static_cast<int>(std::lround(box.bottom * ss_)), y0, clip_.y + clip_.height);
  if (x1 > x0 && y1 > y0) mat_(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(ToScalar(color));
}

void Canvas::StrokeRect(const PixelBox& box, Color color, double width) {
  const Vec2 tl(box.left, box.top), tr(box.right, box.top), br(box.right, box.bottom),
      bl(box.left, box.bottom);
  Line(tl, tr, color, width);
  Line(tr, br, color, width);
  Line(br, bl, color, width);
  Line(bl, tl, color, width);
}

void Canvas::Text(const std::string& text, const Vec2& origin, double scale, Color color,
                  double thickness) {
  if (text.empty() || !origin.allFinite()) return;
  cv::Mat target = Target();
  const cv::Point org(static_cast<int>(std::lround(origin.x() * ss_)) - clip_.x,
                      static_cast<int>(std::lround(origin.y() * ss_)) - clip_.y);
  cv::putText(target, text, org, kFont, scale * ss_, ToScalar(color), Device(thickness),
              cv::LINE_AA);
}

void Canvas::TextVertical(const std::string& text, const Vec2& centre, double scale, Color color,
                          double thickness) {
  if (text.empty() || !centre.allFinite()) return;
  // Draw the text as a coverage mask, turn the mask and blend the colour through it.
  int baseline = 0;
  const int t = Device(thickness);
  const cv::Size size = cv::getTextSize(text, kFont, scale * ss_, t, &baseline);
  const int pad = t + 2;
  cv::Mat mask(size.height + baseline + 2 * pad, size.width + 2 * pad, CV_8U, cv::Scalar(0));
  cv::putText(mask, text, cv::Point(pad, pad + size.height), kFont, scale * ss_, cv::Scalar(255), t,
              cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(mask, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = static_cast<int>(std::lround(centre.x() * ss_)) - turned.cols / 2;
  const int y0 = static_cast<int>(std::lround(centre.y() * ss_)) - turned.rows / 2;
  for (int r = 0; r < turned.rows; ++r) {
    const int y = y0 + r;
    if (y < clip_.y || y >= clip_.y + clip_.height) continue;
    const std::uint8_t* m = turned.ptr<std::uint8_t>(r);
    cv::Vec3b* row = mat_.ptr<cv::Vec3b>(y);
    for (int c = 0; c < turned.cols; ++c) {
      const int x = x0 + c;
      if (m[c] == 0 || x < clip_.x || x >= clip_.x + clip_.width) continue;
      const double a = m[c] / 255.0;
      cv::Vec3b& px = row[x];
      px[0] = static_cast<std::uint8_t>(std::lround((1.0 - a) * px[0] + a * color.r));
      px[1] = static_cast<std::uint8_t>(std::lround((1.0 - a) * px[1] + a * color.g));
      px[2] = static_cast<std::uint8_t>(std::lround((1.0 - a) * px[2] + a * color.b));
    }
  }
}

TextSize Canvas::MeasureText(const std::string& text, double scale, double thickness) {
  if (text.empty()) return {};
  // Measured at a fixed supersample factor so that layout does not depend on the canvas.
  constexpr int kMeasure = 4;
  int baseline = 0;
  const int t = std::max(1, static_cast<int>(std::lround(thickness * kMeasure)));
  const cv::Size size = cv::getTextSize(text, kFont, scale * kMeasure, t, &baseline);
  return {static_cast<double>(size.width) / kMeasure, static_cast<double>(size.height) / kMeasure,
          static_cast<double>(baseline) / kMeasure};
}

Image Canvas::ToImage() const {
  cv::Mat small;
  if (ss_ == 1) {
    small = mat_;
  } else {
    cv::resize(mat_, small, cv::Size(width_, height_), 0.0, 0.0, cv::INTER_AREA);
  }
  Image image(width_, height_);
  for (int y = 0; y < height_; ++y)
    std::memcpy(&image.rgb[3 * static_cast<std::size_t>(y) * width_], small.ptr<std::uint8_t>(y),
                3 * static_cast<std::size_t>(width_));
  return image;
}

}  // namespace motid::internal
