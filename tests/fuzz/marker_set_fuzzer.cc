// Fuzzes ReadMarkerSet: every input must parse or throw motid::Error. What parses must write
// and read back to the same markers.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "motid/core/error.h"
#include "motid/io/marker_set.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  motid::MarkerSet set;
  try {
    set = motid::ReadMarkerSet(in, "fuzz.yaml");
  } catch (const motid::Error&) {
    return 0;
  }
  std::istringstream again(motid::MarkerSetToYaml(set));
  const motid::MarkerSet back = motid::ReadMarkerSet(again, "rewritten.yaml");
  if (back.size() != set.size()) __builtin_trap();
  for (int i = 0; i < set.size(); ++i)
    if (back.markers[i].name != set.markers[i].name ||
        back.markers[i].link != set.markers[i].link ||
        back.markers[i].offset != set.markers[i].offset)
      __builtin_trap();
  return 0;
}
