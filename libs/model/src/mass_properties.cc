#include "motid/model/mass_properties.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "motid/core/error.h"

namespace motid {

namespace {

// Index of each vertex's position among the distinct positions of the mesh.
std::vector<int> WeldedIndices(const TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> ids;
  std::vector<int> welded(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vector3& v = mesh.vertices[i];
    welded[i] = ids.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(ids.size())).first->second;
  }
  return welded;
}

}  // namespace

bool IsClosedMesh(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices.size());
  const std::vector<int> welded = WeldedIndices(mesh);
  // Net traversal count of each undirected edge (lower index first): +1 forward, -1 backward.
  std::map<std::pair<int, int>, int> net;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) return false;
    const int w[3] = {welded[t[0]], welded[t[1]], welded[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = w[k], b = w[(k + 1) % 3];
      if (a < b)
        ++net[{a, b}];
      else
        --net[{b, a}];
    }
  }
  if (net.empty()) return false;
  for (const auto& [edge, count] : net)
    if (count != 0) return false;
  return true;
}

MassProperties ComputeMassProperties(const TriangleMesh& mesh, double density) {
  if (!(density > 0.0) || !std::isfinite(density))
    throw Error("ComputeMassProperties: density must be positive and finite, got " +
                std::to_string(density));
  if (!IsClosedMesh(mesh))
    throw Error("ComputeMassProperties: the mesh (" + std::to_string(mesh.triangles.size()) +
                " triangles) is not a closed, consistently oriented surface");
  // Moments about a point inside the vertex cloud keep the sums well conditioned.
  Vector3 ref = Vector3::Zero();
  for (const Vector3& v : mesh.vertices) ref += v;
  ref /= static_cast<double>(mesh.vertices.size());
  double six_volume = 0.0;  // sum of det[a b c] = 6 * signed volume
  Vector3 first = Vector3::Zero();
  Matrix3 second = Matrix3::Zero();
  double extent = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vector3 a = mesh.vertices[t[0]] - ref;
    const Vector3 b = mesh.vertices[t[1]] - ref;
    const Vector3 c = mesh.vertices[t[2]] - ref;
    extent = std::max({extent, a.norm(), b.norm(), c.norm()});
    // Tetrahedron (0, a, b, c) of signed volume d/6: integral of x is d/24 (a + b + c), integral
    // of x x^T is d/120 (a a^T + b b^T + c c^T + s s^T) with s = a + b + c.
    const double d = a.dot(b.cross(c));
    const Vector3 s = a + b + c;
    six_volume += d;
    first += d * s;
    second += d * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  double volume = six_volume / 6.0;
  Vector3 moment = first / 24.0;
  Matrix3 covariance = second / 120.0;
  if (volume < 0.0) {  // inward-facing triangles
    volume = -volume;
    moment = -moment;
    covariance = -covariance;
  }
  if (!(volume > 1e-12 * extent * extent * extent))
    throw Error("ComputeMassProperties: the mesh encloses no volume");
  const Vector3 com_rel = moment / volume;
  const Matrix3 covariance_com = covariance - volume * com_rel * com_rel.transpose();
  MassProperties out;
  out.volume = volume;
  out.mass = density * volume;
  out.com = ref + com_rel;
  // I = integral of (|x|^2 E - x x^T) dm
  out.inertia_com = density * (covariance_com.trace() * Matrix3::Identity() - covariance_com);
  out.inertia_com = 0.5 * (out.inertia_com + out.inertia_com.transpose()).eval();
  return out;
}

}  // namespace motid
