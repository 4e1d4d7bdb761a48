#include "annotations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ticks.h"

namespace motid::internal {
namespace {

constexpr Color kTextColor{25, 25, 25};
constexpr double kScale = 0.55, kStroke = 1.2;

}  // namespace

void DrawTitle(const std::string& title, Canvas* canvas) {
  if (title.empty()) return;
  constexpr double kTitleScale = 0.75, kTitleStroke = 1.6;
  const TextSize t = Canvas::MeasureText(title, kTitleScale, kTitleStroke);
  const double left = 0.5 * (canvas->width() - t.width);
  // On a band of the background colour, so that nothing drawn under it makes it unreadable.
  PixelBox band{left - 8.0, 4.0, left + t.width + 8.0, 16.0 + t.height()};
  canvas->FillRect(band, kColorWhite);
  canvas->Text(title, {left, 10.0 + t.ascent}, kTitleScale, kTextColor, kTitleStroke);
}

void DrawWorldAxes(const View& view, const Vector3& origin, double length, Canvas* canvas) {
  static constexpr Color kColors[3] = {{220, 50, 50}, {40, 160, 60}, {40, 90, 220}};
  static const char* const kNames[3] = {"x", "y", "z"};
  const Vector3 o = view.ToCamera(origin);
  if (o.z() <= view.near()) return;
  for (int k = 0; k < 3; ++k) {
    const Vector3 tip = view.ToCamera(origin + length * Vector3::Unit(k));
    if (tip.z() <= view.near()) continue;
    const Vec2 a = view.ToPixel(o), b = view.ToPixel(tip);
    canvas->Line(a, b, kColors[k], 2.5);
    const Vec2 d = (b - a).norm() > 1e-9 ? Vec2((b - a).normalized()) : Vec2(1.0, 0.0);
    const TextSize t = Canvas::MeasureText(kNames[k], kScale, kStroke);
    const Vec2 at = b + 10.0 * d;
    canvas->Text(kNames[k], {at.x() - 0.5 * t.width, at.y() + 0.5 * t.ascent}, kScale, kColors[k],
                 kStroke);
  }
}

double DrawScaleBar(const View& view, Canvas* canvas) {
  // Metres per pixel at the target's depth; aim for a bar of about a sixth of the width.
  const double per_pixel = view.target_depth() / view.focal();
  const double length = NiceStep(per_pixel * canvas->width() / 6.0 * 2.0, 2);
  const double pixels = length / per_pixel;
  const double right = canvas->width() - 20.0, y = canvas->height() - 20.0;
  const Vec2 a(right - pixels, y), b(right, y);
  canvas->Line(a, b, kTextColor, 3.0);
  canvas->Line(a + Vec2(0, -6), a + Vec2(0, 6), kTextColor, 2.0);
  canvas->Line(b + Vec2(0, -6), b + Vec2(0, 6), kTextColor, 2.0);
  char text[32];
  std::snprintf(text, sizeof(text), "%g m", length);
  const TextSize t = Canvas::MeasureText(text, kScale, kStroke);
  canvas->Text(text, {0.5 * (a.x() + b.x() - t.width), y - 10.0}, kScale, kTextColor, kStroke);
  return length;
}

bool DrawPointLabel(const View& view, const Vector3& p, const std::string& text, Color color,
                    Canvas* canvas, std::vector<PixelBox>* taken) {
  const Vector3 c = view.ToCamera(p);
  if (c.z() <= view.near() || text.empty()) return false;
  const Vec2 at = view.ToPixel(c);
  const TextSize t = Canvas::MeasureText(text, kScale, kStroke);
  // Kept inside the image, below the title's band.
  const double x = std::clamp(at.x() - 0.5 * t.width, 4.0, canvas->width() - t.width - 4.0);
  const double y = std::clamp(at.y() - 14.0, 44.0 + t.ascent, canvas->height() - 4.0);
  if (taken != nullptr) {
    PixelBox box;  // with a small margin
    box.left = x - 3.0;
    box.right = x + t.width + 3.0;
    box.top = y - t.ascent - 2.0;
    box.bottom = y + t.descent + 2.0;
    for (const PixelBox& b : *taken)
      if (box.left < b.right && b.left < box.right && box.top < b.bottom && b.top < box.bottom)
        return false;
    taken->push_back(box);
  }
  canvas->Text(text, {x, y}, kScale, color, kStroke);
  return true;
}

void DrawMarkerLegend(const RenderOptions& o, bool model, bool measured, Canvas* canvas) {
  if (!model && !measured) return;
  const char* kModel = "model markers";
  const char* kMeasured = "measured markers";
  const TextSize t = Canvas::MeasureText(kMeasured, kScale, kStroke);
  const double row = 1.6 * t.height(), pad = 8.0, symbol = 18.0;
  const int rows = (model ? 1 : 0) + (measured ? 1 : 0);
  PixelBox box;
  box.left = 12;
  box.bottom = canvas->height() - 12;
  box.right = box.left + 2 * pad + symbol + t.width;
  box.top = box.bottom - 2 * pad - rows * row;
  canvas->FillRect(box, o.background);
  canvas->StrokeRect(box, {160, 160, 160}, 1.0);
  double y = box.top + pad + 0.5 * row;
  const double r = std::max(o.marker_size, 3.0);
  const Vec2 text_offset(box.left + pad + symbol, 0.5 * t.ascent);
  if (model) {
    canvas->FillCircle({box.left + pad + 0.5 * symbol - 2, y}, r, o.model_marker_color);
    canvas->Text(kModel, {text_offset.x(), y + text_offset.y()}, kScale, kTextColor, kStroke);
    y += row;
  }
  if (measured) {
    const Vec2 c(box.left + pad + 0.5 * symbol - 2, y);
    canvas->Line(c + Vec2(-r, -r), c + Vec2(r, r), o.measured_marker_color, 2.0);
    canvas->Line(c + Vec2(-r, r), c + Vec2(r, -r), o.measured_marker_color, 2.0);
    canvas->Text(kMeasured, {text_offset.x(), y + text_offset.y()}, kScale, kTextColor, kStroke);
  }
}

std::string TimeLabel(double seconds) {
  char text[48];
  std::snprintf(text, sizeof(text), "t = %.3g s", seconds);
  return text;
}

}  // namespace motid::internal
