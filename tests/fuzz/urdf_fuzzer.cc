// Fuzzes ParseUrdfModel: every input must parse or throw motid::Error (never crash, hang or throw
// anything else). What parses is written again and must read back with the same links.
#include <cstddef>
#include <cstdint>
#include <string>

#include "motid/core/error.h"
#include "motid/model/urdf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the options, the rest is the document.
  const std::uint8_t choice = data[0];
  motid::UrdfOptions options;
  options.use_ros_package_path = false;
  options.base_directory = "/nonexistent";
  options.floating_base = (choice & 1) != 0;
  options.read_geometry = (choice & 2) != 0;
  options.missing_meshes = motid::UrdfMissingMesh::kSkipWithWarning;
  options.zero_inertia = static_cast<motid::UrdfZeroInertia>((choice >> 2) % 3);
  const std::string xml(reinterpret_cast<const char*>(data + 1), size - 1);
  motid::UrdfModel model;
  try {
    model = motid::ParseUrdfModel(xml, "fuzz.urdf", options);
  } catch (const motid::Error&) {
    return 0;
  }
  std::string text;
  try {
    text = motid::UrdfString(model.model);
  } catch (const motid::Error&) {
    return 0;  // what URDF cannot hold (e.g. a link named "world" among several roots)
  }
  motid::UrdfOptions plain;
  plain.zero_inertia = motid::UrdfZeroInertia::kAcceptZero;
  const motid::Model back = motid::ParseUrdf(text, "written.urdf", plain);
  if (back.num_links() != model.model.num_links() || back.nq() != model.model.nq())
    __builtin_trap();
  return 0;
}
