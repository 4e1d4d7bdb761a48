// Fuzzes ParseOsim: every input must parse or throw motid::Error (never crash, hang or throw
// anything else). What parses and OpenSim can hold is written again and must read back with the
// same links and coordinates.
#include <cstddef>
#include <cstdint>
#include <string>

#include "motid/core/error.h"
#include "motid/model/osim.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  motid::OsimModel model;
  try {
    model = motid::ParseOsim(xml, "fuzz.osim");
  } catch (const motid::Error&) {
    return 0;
  }
  std::string text;
  try {
    text = motid::OsimString(model);
  } catch (const motid::Error&) {
    return 0;  // what OpenSim cannot hold (rotation-vector joints, composed functions)
  }
  const motid::OsimModel back = motid::ParseOsim(text, "written.osim");
  if (back.model.num_links() != model.model.num_links() || back.model.nq() != model.model.nq())
    __builtin_trap();
  return 0;
}
