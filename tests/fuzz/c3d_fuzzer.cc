// Fuzzes ReadC3d: every input must parse or throw motid::Error. What parses and encodes again
// must decode again with the same sizes and without layout warnings.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "motid/core/error.h"
#include "motid/io/c3d.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  motid::C3dData c3d;
  try {
    c3d = motid::ReadC3d(std::span<const std::uint8_t>(data, size), "fuzz.c3d");
  } catch (const motid::Error&) {
    return 0;
  }
  std::vector<std::uint8_t> bytes;
  try {
    bytes = motid::EncodeC3d(
        c3d, {.processor = c3d.processor,
              .float_storage = c3d.float_storage,
              .units = c3d.markers.source_units,
              .analog_samples_per_frame = std::max(1, c3d.analog.samples_per_frame)});
  } catch (const motid::Error&) {
    return 0;  // e.g. more points than the parameter section can describe
  }
  const motid::C3dData back = motid::ReadC3d(bytes, "encoded.c3d");
  if (back.markers.num_frames() != c3d.markers.num_frames() ||
      back.markers.num_markers() != c3d.markers.num_markers() ||
      back.analog.values.rows() != c3d.analog.values.rows() || !back.warnings.empty())
    __builtin_trap();  // a written file is self-consistent: no layout warnings
  return 0;
}
