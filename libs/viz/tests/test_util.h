// Shared helpers of the viz tests.
#pragma once

#include <filesystem>
#include <string>

#include "motid/viz/color.h"
#include "motid/viz/image.h"

namespace motid::testing {

/// A fresh, empty folder for the running test under the system's temporary folder; removed with
/// its contents when the test program ends.
std::filesystem::path ScratchFolder();

/// True if `c` is within `tolerance` of `expected` in every channel.
bool Near(Color c, Color expected, int tolerance);

/// Pixels of `image` inside [x0, x1) x [y0, y1) (clamped) for which `near` holds.
int CountPixels(const Image& image, int x0, int y0, int x1, int y1, Color expected, int tolerance);

/// The image at `path` read back with OpenCV, as RGB; empty if unreadable.
Image ReadBack(const std::filesystem::path& path);

}  // namespace motid::testing
