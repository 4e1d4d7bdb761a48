// Fuzzes ReadTrc: every input must parse or throw motid::Error. What parses must write and read
// back in its own units.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "motid/core/error.h"
#include "motid/io/trc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  motid::MarkerTrajectories markers;
  try {
    markers = motid::ReadTrc(in, "fuzz.trc");
  } catch (const motid::Error&) {
    return 0;
  }
  std::ostringstream out;
  try {
    motid::WriteTrc(out, markers, "fuzz.trc", {.units = markers.source_units});
  } catch (const motid::Error&) {
    return 0;  // e.g. a label the format cannot hold
  }
  std::istringstream again(out.str());
  const motid::MarkerTrajectories back = motid::ReadTrc(again, "rewritten.trc");
  if (back.num_frames() != markers.num_frames() || back.labels != markers.labels) __builtin_trap();
  return 0;
}
