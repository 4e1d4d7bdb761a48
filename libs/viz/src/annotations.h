// What makes a rendered picture readable on its own: a title, world axes, a scale bar, labels
// next to points and a legend of the marker symbols.
#pragma once

#include <string>
#include <vector>

#include "canvas.h"
#include "motid/viz/color.h"
#include "motid/viz/render.h"
#include "view.h"

namespace motid::internal {

/// `title` centred at the top of the image on a white band (nothing when empty).
void DrawTitle(const std::string& title, Canvas* canvas);

/// The world x, y, z axes from `origin` [m], `length` [m] long, red, green and blue, each
/// labelled at its tip. Axes behind the camera are skipped.
void DrawWorldAxes(const View& view, const Vector3& origin, double length, Canvas* canvas);

/// A horizontal bar at the bottom right as long as a round length in metres appears at the
/// depth of the camera target, labelled with that length ("0.5 m"). Returns the length [m].
double DrawScaleBar(const View& view, Canvas* canvas);

/// `text` centred a little above the image point of `p` [m], kept inside the image and below
/// the title's band (skipped behind the camera). With `taken` (may be null), the label is also
/// skipped where it would overlap a box in `taken`, and its box is added when drawn. Returns
/// whether it was drawn.
bool DrawPointLabel(const View& view, const Vector3& p, const std::string& text, Color color,
                    Canvas* canvas, std::vector<PixelBox>* taken = nullptr);

/// A framed legend at the bottom left: a filled dot "model markers" and a cross "measured
/// markers" in the colours of `o`, for the kinds that are drawn.
void DrawMarkerLegend(const RenderOptions& o, bool model, bool measured, Canvas* canvas);

/// "t = 1.25 s" with 3 significant digits.
std::string TimeLabel(double seconds);

}  // namespace motid::internal
