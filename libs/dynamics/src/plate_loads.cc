#include "motid/dynamics/plate_loads.h"

#include <cmath>
#include <limits>

#include "motid/core/error.h"

namespace motid {

ExternalLoadsSpec PlateLoadsSpec(const std::vector<std::string>& bodies, int num_plates) {
  if (static_cast<int>(bodies.size()) != num_plates)
    throw Error("force plates: " + std::to_string(bodies.size()) + " bodies given for " +
                std::to_string(num_plates) + " plates");
  ExternalLoadsSpec spec;
  spec.file = "force plates";
  for (int k = 1; k <= num_plates; ++k) {
    const std::string& body = bodies[static_cast<std::size_t>(k - 1)];
    if (body.empty()) continue;
    // (Appending avoids GCC 12's false -Wrestrict on "literal" + std::string temporaries.)
    const std::string n = std::to_string(k);
    ExternalForceSpec f;
    f.name = std::string("plate").append(n);
    f.applied_to_body = body;
    f.force_identifier = std::string("f").append(n).append("_");
    f.point_identifier = std::string("p").append(n).append("_");
    f.torque_identifier = std::string("m").append(n).append("_");
    f.line = k;
    spec.forces.push_back(f);
  }
  return spec;
}

std::vector<std::string> AssignPlatesToBodies(
    const Model& model, const ForcePlateData& plates, const std::vector<std::string>& candidates,
    const std::vector<std::vector<Vector3>>& link_points,
    const std::function<void(double, std::vector<Transform>*)>& world_poses,
    const PlateAssignmentOptions& options) {
  std::vector<int> links;
  for (const std::string& c : candidates) {
    const int link = model.FindLink(c);
    if (link < 0)
      throw Error("force plates: candidate body '" + c + "' is not a link of the model");
    links.push_back(link);
  }
  std::vector<std::string> out(plates.plates.size());
  std::vector<Transform> poses;
  for (std::size_t p = 0; p < plates.plates.size(); ++p) {
    const ForcePlateSignals& s = plates.plates[p];
    const Eigen::VectorXd normal_force = (s.force * s.rotation.col(2)).cwiseAbs();
    const double threshold =
        std::max(options.contact_threshold, options.contact_fraction * normal_force.maxCoeff());
    std::vector<double> distance(links.size(), 0.0);
    int samples = 0;
    // About 100 samples over the trial are enough to judge which foot stands on the plate.
    const Eigen::Index step = std::max<Eigen::Index>(1, plates.time.size() / 200);
    for (Eigen::Index k = 0; k < plates.time.size(); k += step) {
      if (!(normal_force[k] > threshold) || std::isnan(s.cop(k, 0))) continue;
      world_poses(plates.time[k], &poses);
      const Vector3 cop = s.cop.row(k).transpose();
      for (std::size_t c = 0; c < links.size(); ++c) {
        const Transform& A = poses[static_cast<std::size_t>(links[c])];
        double nearest = (A.p - cop).norm();
        if (c < link_points.size())
          for (const Vector3& r : link_points[c])
            nearest = std::min(nearest, (A.p + A.R * r - cop).norm());
        distance[c] += nearest;
      }
      ++samples;
    }
    if (samples == 0) continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < links.size(); ++c) {
      const double mean = distance[c] / samples;
      if (mean < best && mean <= options.max_distance) best = mean, out[p] = candidates[c];
    }
  }
  return out;
}

}  // namespace motid
