// Helpers for the mesh and URDF tests: closed test meshes, mesh files in several formats, a
// scratch folder and model comparison.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "motid/model/mesh.h"
#include "motid/model/model.h"

namespace motid::testing {

/// The source tree's data folder.
inline std::filesystem::path DataDir() { return std::filesystem::path(MOTID_DATA_DIR); }

/// A fresh folder under the system temp folder, removed with its content on destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device entropy;
    const auto base = std::filesystem::temp_directory_path();
    do {
      path_ = base / ("motid_test_" + std::to_string(entropy()));
    } while (!std::filesystem::create_directory(path_));
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

/// Box of edge lengths `size` centred on `center`: 8 vertices, 12 outward triangles.
inline TriangleMesh MakeBoxMesh(const Vector3& size, const Vector3& center = Vector3::Zero()) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k) {
    const Vector3 corner((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
    m.vertices.push_back(center + size.cwiseProduct(corner));
  }
  // Faces as corner quads, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

/// Cylinder of `radius` and `length` along z, centred on the origin, with `segments` sides.
inline TriangleMesh MakeCylinderMesh(double radius, double length, int segments) {
  TriangleMesh m;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -0.5 * length);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.5 * length);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -0.5 * length);
  m.vertices.emplace_back(0.0, 0.0, 0.5 * length);
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % segments), t1 = b1 + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(bottom + 1, t0, t1);
  }
  return m;
}

/// Sum of det[a b c] over the triangles: 6 x the signed volume (> 0 for outward triangles).
inline double SixSignedVolume(const TriangleMesh& m) {
  double s = 0.0;
  for (const Eigen::Vector3i& t : m.triangles)
    s += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return s;
}

/// Binary STL (single-precision coordinates).
inline void WriteBinaryStl(const TriangleMesh& m, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = "motid test mesh";
  out.write(header, sizeof(header));
  const std::uint32_t n = static_cast<std::uint32_t>(m.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), sizeof(n));
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vector3 normal = (m.vertices[t[1]] - m.vertices[t[0]])
                               .cross(m.vertices[t[2]] - m.vertices[t[0]])
                               .normalized();
    float values[12];
    for (int i = 0; i < 3; ++i) values[i] = static_cast<float>(normal[i]);
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 3; ++i) values[3 + 3 * c + i] = static_cast<float>(m.vertices[t[c]][i]);
    out.write(reinterpret_cast<const char*>(values), sizeof(values));
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), sizeof(attribute));
  }
  ASSERT_TRUE(out.good()) << path;
}

inline std::string Xyz(const Vector3& v) {
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "%.9g %.9g %.9g", v.x(), v.y(), v.z());
  return buffer;
}

inline void WriteAsciiStl(const TriangleMesh& m, const std::string& path) {
  std::string s = "solid test\n";
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vector3 normal = (m.vertices[t[1]] - m.vertices[t[0]])
                               .cross(m.vertices[t[2]] - m.vertices[t[0]])
                               .normalized();
    s += "facet normal " + Xyz(normal) + "\n outer loop\n";
    for (int c = 0; c < 3; ++c) s += "  vertex " + Xyz(m.vertices[t[c]]) + "\n";
    s += " endloop\nendfacet\n";
  }
  WriteText(path, s + "endsolid test\n");
}

/// Wavefront OBJ, triangles written as quads where `quads` pairs consecutive triangles that share
/// their first and third corners (as MakeBoxMesh lays them out), to exercise triangulation.
inline void WriteObj(const TriangleMesh& m, const std::string& path, bool quads = false) {
  std::string s = "# test mesh\no test\n";
  for (const Vector3& v : m.vertices) s += "v " + Xyz(v) + "\n";
  for (size_t k = 0; k < m.triangles.size(); ++k) {
    const Eigen::Vector3i& t = m.triangles[k];
    if (quads && k + 1 < m.triangles.size()) {
      const Eigen::Vector3i& u = m.triangles[k + 1];
      s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + " " + std::to_string(u[2] + 1) + "\n";
      ++k;
    } else {
      s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
    }
  }
  WriteText(path, s);
}

/// COLLADA 1.4.1 with the mesh under one node translated by `offset` (file units), the file
/// unit being `meter` metres and its up axis Z.
inline void WriteDae(const TriangleMesh& m, const std::string& path, double meter,
                     const Vector3& offset) {
  std::string positions, indices;
  for (const Vector3& v : m.vertices) positions += Xyz(v) + " ";
  for (const Eigen::Vector3i& t : m.triangles)
    indices += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " ";
  char unit[64], matrix[256];
  std::snprintf(unit, sizeof(unit), "%.17g", meter);
  std::snprintf(matrix, sizeof(matrix), "1 0 0 %.17g 0 1 0 %.17g 0 0 1 %.17g 0 0 0 1", offset.x(),
                offset.y(), offset.z());
  std::string s = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  s += "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n";
  s += " <asset><unit name=\"u\" meter=\"" + std::string(unit) + "\"/>";
  s += "<up_axis>Z_UP</up_axis></asset>\n";
  s += " <library_geometries><geometry id=\"g\"><mesh>\n";
  s += "  <source id=\"p\">\n";
  s += "   <float_array id=\"pa\" count=\"" + std::to_string(3 * m.vertices.size()) + "\">";
  s += positions + "</float_array>\n";
  s += "   <technique_common><accessor source=\"#pa\" count=\"";
  s += std::to_string(m.vertices.size()) + "\" stride=\"3\">";
  s += "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>";
  s += "<param name=\"Z\" type=\"float\"/></accessor></technique_common>\n";
  s += "  </source>\n";
  s += "  <vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n";
  s += "  <triangles count=\"" + std::to_string(m.triangles.size()) + "\">";
  s += "<input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/>";
  s += "<p>" + indices + "</p></triangles>\n";
  s += " </mesh></geometry></library_geometries>\n";
  s += " <library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">";
  s += "<matrix>" + std::string(matrix) + "</matrix><instance_geometry url=\"#g\"/>";
  s += "</node></visual_scene></library_visual_scenes>\n";
  s += " <scene><instance_visual_scene url=\"#s\"/></scene>\n";
  s += "</COLLADA>\n";
  WriteText(path, s);
}

inline void ExpectLimitEq(double a, double b, const std::string& what) {
  if (std::isinf(a) || std::isinf(b)) {
    EXPECT_EQ(a, b) << what;
  } else {
    EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(a))) << what;
  }
}

struct CompareOptions {
  double tol = 1e-12;           ///< placements, axes, inertias
  bool root_joint_name = true;  ///< compare the joint name of the first root
  bool same_order = true;       ///< false: match the links of `b` to those of `a` by name
};

/// Index in `b` of link i of `a`: the same index, or the link of the same name.
inline int MatchingLink(const Model& a, const Model& b, int i, bool same_order) {
  return same_order ? i : b.FindLink(a.link(i).name);
}

/// Same tree, names, joint types, axes, placements, inertias and limits.
inline void ExpectSameModel(const Model& a, const Model& b, const CompareOptions& o = {}) {
  EXPECT_EQ(a.name(), b.name());
  ASSERT_EQ(a.num_links(), b.num_links()) << a.name();
  ASSERT_EQ(a.nv(), b.nv()) << a.name();
  const double tol = o.tol;
  for (int i = 0; i < a.num_links(); ++i) {
    const Link& x = a.link(i);
    const std::string what = a.name() + " link " + std::to_string(i) + " '" + x.name + "'";
    const int j = MatchingLink(a, b, i, o.same_order);
    ASSERT_GE(j, 0) << what << " missing";
    const Link& y = b.link(j);
    EXPECT_EQ(x.name, y.name) << what;
    if (i > 0 || o.root_joint_name) {
      EXPECT_EQ(x.joint_name, y.joint_name) << what;
    }
    EXPECT_EQ(x.parent < 0 ? "" : a.link(x.parent).name, y.parent < 0 ? "" : b.link(y.parent).name)
        << what;
    ASSERT_EQ(x.joint.index(), y.joint.index()) << what;
    if (const auto* r = std::get_if<RevoluteJoint>(&x.joint)) {
      EXPECT_LT((r->axis - std::get<RevoluteJoint>(y.joint).axis).norm(), tol) << what;
    }
    if (const auto* p = std::get_if<PrismaticJoint>(&x.joint)) {
      EXPECT_LT((p->axis - std::get<PrismaticJoint>(y.joint).axis).norm(), tol) << what;
    }
    EXPECT_LT((x.placement.R - y.placement.R).norm(), tol) << what;
    EXPECT_LT((x.placement.p - y.placement.p).norm(), tol) << what;
    EXPECT_NEAR(x.inertia.mass(), y.inertia.mass(), tol) << what;
    EXPECT_LT((x.inertia.first_moment() - y.inertia.first_moment()).norm(), tol) << what;
    EXPECT_LT((x.inertia.inertia_origin() - y.inertia.inertia_origin()).norm(), tol) << what;
    ExpectLimitEq(x.limits.lower, y.limits.lower, what + " lower");
    ExpectLimitEq(x.limits.upper, y.limits.upper, what + " upper");
    ExpectLimitEq(x.limits.velocity, y.limits.velocity, what + " velocity");
    ExpectLimitEq(x.limits.effort, y.limits.effort, what + " effort");
  }
}

/// Coordinates of `a` (nv) rearranged into the coordinate order of `b`, matching links by name.
inline VectorX MapCoordinates(const Model& a, const Model& b, const VectorX& x) {
  VectorX y(b.nv());
  for (int i = 0; i < a.num_links(); ++i) {
    const Link& l = a.link(i);
    const int j = b.FindLink(l.name);
    y.segment(b.link(j).idx_v, l.nv) = x.segment(l.idx_v, l.nv);
  }
  return y;
}

}  // namespace motid::testing
