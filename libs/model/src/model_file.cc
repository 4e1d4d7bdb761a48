#include "motid/model/model_file.h"

#include <algorithm>
#include <cctype>

#include "motid/core/error.h"
#include "motid/model/coordinate_names.h"

namespace motid {

namespace {

// The names every motid table uses for a model's coordinates (CoordinateNames).
std::vector<OsimCoordinate> UrdfCoordinates(const Model& model) {
  const std::vector<std::string> names = CoordinateNames(model);
  std::vector<OsimCoordinate> out;
  for (const Link& l : model.links()) {
    for (int k = 0; k < l.nv; ++k) {
      OsimCoordinate c;
      c.index = l.idx_v + k;
      c.name = names[static_cast<std::size_t>(c.index)];
      if (l.nv == 1) {
        c.range_min = l.limits.lower;
        c.range_max = l.limits.upper;
      }
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

LoadedModel LoadModel(const std::filesystem::path& path, const ModelLoadOptions& options) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  LoadedModel out;
  if (ext == ".urdf") {
    out.model = ReadUrdf(path.string(), options.urdf);
    out.coordinates = UrdfCoordinates(out.model);
    out.format = "urdf";
    return out;
  }
  if (ext == ".osim") {
    OsimModel m = ReadOsim(path);
    out.model = std::move(m.model);
    out.coordinates = std::move(m.coordinates);
    out.markers = std::move(m.markers);
    out.ignored = std::move(m.ignored);
    out.format = "osim";
    return out;
  }
  throw Error(path.string() + ": unknown model format '" + path.extension().string() +
              "' (expected .urdf or .osim)");
}

}  // namespace motid
