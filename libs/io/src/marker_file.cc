#include "motid/io/marker_file.h"

#include <cctype>

#include "motid/core/error.h"
#include "motid/io/c3d.h"
#include "motid/io/trc.h"

namespace motid {
namespace {

std::string LowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

bool IsMarkerFile(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".trc" || ext == ".c3d";
}

MarkerTrajectories ReadMarkerFile(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".trc") return ReadTrc(path);
  if (ext == ".c3d") return ReadC3d(path).markers;
  throw Error(path.string() + ": unknown marker format '" + ext +
              "' (expected a .trc or .c3d file)");
}

}  // namespace motid
