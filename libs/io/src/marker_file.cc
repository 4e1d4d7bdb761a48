#include "motid/io/marker_file.h"

#include "motid/core/error.h"
#include "motid/core/file_extension.h"
#include "motid/io/c3d.h"
#include "motid/io/trc.h"

namespace motid {

bool IsMarkerFile(const std::filesystem::path& path) {
  const std::string ext = LowerCaseExtension(path);
  return ext == ".trc" || ext == ".c3d";
}

MarkerTrajectories ReadMarkerFile(const std::filesystem::path& path) {
  const std::string ext = LowerCaseExtension(path);
  if (ext == ".trc") return ReadTrc(path);
  if (ext == ".c3d") return ReadC3d(path).markers;
  throw Error(path.string() + ": unknown marker format '" + ext +
              "' (expected a .trc or .c3d file)");
}

}  // namespace motid
