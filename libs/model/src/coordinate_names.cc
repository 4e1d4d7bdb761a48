#include "motid/model/coordinate_names.h"

namespace motid {

std::vector<std::string> CoordinateNames(const Model& model) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(model.nv()));
  for (const Link& link : model.links())
    for (int k = 0; k < link.nv; ++k)
      names.push_back(!link.coordinate_names.empty() ? link.coordinate_names[k]
                      : link.nv == 1                 ? link.joint_name
                                     : link.joint_name + "[" + std::to_string(k) + "]");
  return names;
}

}  // namespace motid
