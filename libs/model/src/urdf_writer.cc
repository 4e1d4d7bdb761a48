// URDF writing (conventions in urdf.h and docs/urdf.md).

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>

#include <Eigen/Geometry>

#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/model/urdf.h"
#include "urdf_internal.h"

namespace motid {

namespace {

namespace fs = std::filesystem;
using internal::FormatDouble;

std::string Escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Attr(std::string_view name, std::string_view value) {
  std::string out(" ");
  out.append(name).append("=\"").append(Escape(value)).append("\"");
  return out;
}

std::string Numbers(const double* x, int n) {
  std::string out;
  for (int k = 0; k < n; ++k) {
    if (k > 0) out += ' ';
    out += FormatDouble(x[k]);
  }
  return out;
}
std::string Numbers(const Vector3& v) { return Numbers(v.data(), 3); }

std::string Limit(double x) {
  if (x == std::numeric_limits<double>::infinity()) return FormatDouble(internal::kUrdfInfinity);
  if (x == -std::numeric_limits<double>::infinity()) return FormatDouble(-internal::kUrdfInfinity);
  return FormatDouble(x);
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll). Roll is taken first and divided out, which keeps
// the reconstructed rotation accurate to rounding even near pitch = +-pi/2, where roll and yaw
// separately are ill-determined.
Vector3 RpyFromRotation(const Matrix3& R) {
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const Matrix3 M = R * Eigen::AngleAxisd(-roll, Vector3::UnitX()).toRotationMatrix();
  const double yaw = std::atan2(-M(0, 1), M(1, 1));
  const double pitch = std::atan2(-M(2, 0), M(2, 2));
  return Vector3(roll, pitch, yaw);
}

std::string Origin(const Transform& t, const std::string& indent) {
  if (t.R == Matrix3::Identity() && t.p.isZero(0.0)) return "";
  std::string out = indent + "<origin" + Attr("xyz", Numbers(t.p));
  if (t.R != Matrix3::Identity()) out += Attr("rpy", Numbers(RpyFromRotation(t.R)));
  return out + "/>\n";
}

class NameSet {
 public:
  void Add(const std::string& name) { used_.insert(name); }
  /// `base`, or `base_1`, `base_2`, ... if taken; the result is then taken.
  std::string Unique(const std::string& base) {
    std::string name = base;
    for (int k = 1; used_.count(name) > 0; ++k) name = base + "_" + std::to_string(k);
    used_.insert(name);
    return name;
  }

 private:
  std::set<std::string> used_;
};

class UrdfWriter {
 public:
  /// `geometry` may be null; `output_directory` set: mesh paths relative to it.
  UrdfWriter(const Model& model, const UrdfModel* geometry,
             std::optional<fs::path> output_directory)
      : model_(model), geometry_(geometry), output_directory_(std::move(output_directory)) {}

  std::string Write() {
    for (const Link& l : model_.links()) {
      if (l.name == "world")
        throw Error("link 'world': the name is reserved for the URDF world link");
      if (std::holds_alternative<CoupledJoint>(l.joint))
        throw Error("joint '" + l.joint_name +
                    "': a coupled joint cannot be written to URDF (write the model as .osim)");
      link_names_.Add(l.name);
      joint_names_.Add(l.joint_name);
    }
    link_names_.Add("world");
    int roots = 0;
    for (const Link& l : model_.links()) roots += l.parent < 0 ? 1 : 0;
    const Link& first = model_.link(0);
    const bool implicit_root = roots == 1 && std::holds_alternative<FixedJoint>(first.joint) &&
                               first.placement.R == Matrix3::Identity() &&
                               first.placement.p.isZero(0.0);
    if (geometry_ != nullptr) CheckGeometry();
    out_ = "<?xml version=\"1.0\"?>\n<robot" + Attr("name", model_.name()) + ">\n";
    if (!implicit_root) out_ += "  <link name=\"world\"/>\n";
    for (int i = 0; i < model_.num_links(); ++i) {
      const Link& l = model_.link(i);
      const std::string parent = l.parent < 0 ? "world" : model_.link(l.parent).name;
      if (std::holds_alternative<SphericalJoint>(l.joint)) {
        WriteSphericalJoint(i, parent);
      } else {
        WriteLink(i);
        if (!(i == 0 && implicit_root)) WriteJoint(l, parent);
      }
    }
    out_ += markers_;
    out_ += "</robot>\n";
    return out_;
  }

 private:
  void CheckGeometry() const {
    auto check = [&](const std::vector<LinkGeometry>& list, const char* kind) {
      for (size_t k = 0; k < list.size(); ++k) {
        if (list[k].link < 0 || list[k].link >= model_.num_links()) {
          throw Error(std::string(kind) + " " + std::to_string(k) + ": link index " +
                      std::to_string(list[k].link) + " does not exist");
        }
      }
    };
    check(geometry_->visuals, "visual");
    check(geometry_->collisions, "collision");
  }

  void WriteLink(int i) {
    const Link& l = model_.link(i);
    const std::string where = "link '" + l.name + "'";
    std::string body;
    const SpatialInertia& I = l.inertia;
    if (I.mass() > 0.0) {
      const Vector3 c = I.com();
      const Matrix3 Ic = I.inertia_com();
      const double values[6] = {Ic(0, 0), 0.5 * (Ic(0, 1) + Ic(1, 0)), 0.5 * (Ic(0, 2) + Ic(2, 0)),
                                Ic(1, 1), 0.5 * (Ic(1, 2) + Ic(2, 1)), Ic(2, 2)};
      static const char* const kNames[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
      body += "    <inertial>\n";
      if (!c.isZero(0.0)) body += "      <origin" + Attr("xyz", Numbers(c)) + "/>\n";
      body += "      <mass" + Attr("value", FormatDouble(I.mass())) + "/>\n";
      body += "      <inertia";
      for (int k = 0; k < 6; ++k) body += Attr(kNames[k], FormatDouble(values[k]));
      body += "/>\n    </inertial>\n";
    } else if (!I.first_moment().isZero(0.0) || !I.inertia_origin().isZero(0.0)) {
      throw Error(where + ": a massless link with non-zero inertia cannot be written to URDF");
    }
    if (geometry_ != nullptr) {
      for (const LinkGeometry& g : geometry_->visuals)
        if (g.link == i) body += GeometryElement(g, "visual", l.name);
      for (const LinkGeometry& g : geometry_->collisions)
        if (g.link == i) body += GeometryElement(g, "collision", l.name);
    }
    if (body.empty())
      out_ += "  <link" + Attr("name", l.name) + "/>\n";
    else
      out_ += "  <link" + Attr("name", l.name) + ">\n" + body + "  </link>\n";
  }

  std::string MeshFilename(const MeshGeometry& m) const {
    if (m.filename.rfind("package://", 0) == 0 || m.path.empty()) return m.filename;
    if (!output_directory_) return m.path;
    return fs::path(m.path).lexically_proximate(*output_directory_).string();
  }

  std::string GeometryElement(const LinkGeometry& g, const char* kind, const std::string& link) {
    std::string out = "    <" + std::string(kind) + (g.name.empty() ? "" : Attr("name", g.name)) +
                      ">\n" + Origin(g.origin, "      ") + "      <geometry>\n        ";
    if (const auto* box = std::get_if<BoxGeometry>(&g.geometry)) {
      out += "<box" + Attr("size", Numbers(box->size)) + "/>";
    } else if (const auto* cyl = std::get_if<CylinderGeometry>(&g.geometry)) {
      out += "<cylinder" + Attr("radius", FormatDouble(cyl->radius)) +
             Attr("length", FormatDouble(cyl->length)) + "/>";
    } else if (const auto* sphere = std::get_if<SphereGeometry>(&g.geometry)) {
      out += "<sphere" + Attr("radius", FormatDouble(sphere->radius)) + "/>";
    } else {
      const auto& mesh = std::get<MeshGeometry>(g.geometry);
      out += "<mesh" + Attr("filename", MeshFilename(mesh));
      if (mesh.scale != Vector3::Ones()) out += Attr("scale", Numbers(mesh.scale));
      out += "/>";
    }
    out += "\n      </geometry>\n";
    if (std::string_view(kind) == "visual" && g.color) {
      // urdfdom shares materials by name across the document, so a name maps to one colour.
      std::string name = g.material.empty() ? link + "_material" : g.material;
      const auto same = materials_.find(name);
      if (same == materials_.end() || same->second != *g.color) {
        if (same != materials_.end()) name = material_names_.Unique(name);
        material_names_.Add(name);
        materials_.emplace(name, *g.color);
      }
      out += "      <material" + Attr("name", name) + "><color" +
             Attr("rgba", Numbers(g.color->data(), 4)) + "/></material>\n";
    }
    return out + "    </" + std::string(kind) + ">\n";
  }

  void WriteJoint(const Link& l, const std::string& parent) {
    std::string type, axis, limit;
    if (std::holds_alternative<FixedJoint>(l.joint)) {
      type = "fixed";
    } else if (std::holds_alternative<FreeJoint>(l.joint)) {
      type = "floating";
    } else {
      const JointLimits& lim = l.limits;
      const bool prismatic = std::holds_alternative<PrismaticJoint>(l.joint);
      const Vector3& a = prismatic ? std::get<PrismaticJoint>(l.joint).axis
                                   : std::get<RevoluteJoint>(l.joint).axis;
      axis = "    <axis" + Attr("xyz", Numbers(a)) + "/>\n";
      const bool continuous = !prismatic && std::isinf(lim.lower) && std::isinf(lim.upper) &&
                              lim.lower < 0.0 && lim.upper > 0.0;
      type = prismatic ? "prismatic" : continuous ? "continuous" : "revolute";
      const bool has_rates = std::isfinite(lim.velocity) || std::isfinite(lim.effort);
      if (!continuous || has_rates) {
        limit = "    <limit";
        if (!continuous) limit += Attr("lower", Limit(lim.lower)) + Attr("upper", Limit(lim.upper));
        limit += Attr("effort", Limit(lim.effort)) + Attr("velocity", Limit(lim.velocity)) + "/>\n";
      }
    }
    out_ += "  <joint" + Attr("name", l.joint_name) + Attr("type", type) + ">\n" +
            Origin(l.placement, "    ") + "    <parent" + Attr("link", parent) + "/>\n" +
            "    <child" + Attr("link", l.name) + "/>\n" + axis + limit + "  </joint>\n";
  }

  void WriteSphericalJoint(int i, const std::string& parent) {
    const Link& l = model_.link(i);
    // The marker lists its three joints separated by blanks: names holding blanks cannot be
    // read back.
    if (l.joint_name.find_first_of(" \t\r\n") != std::string::npos)
      throw Error("spherical joint '" + l.joint_name +
                  "': a name with blanks or line breaks cannot be written to URDF (the "
                  "<motid_spherical> joints attribute separates names by blanks)");
    const std::string jx = joint_names_.Unique(l.joint_name + "_x");
    const std::string jy = joint_names_.Unique(l.joint_name + "_y");
    const std::string jz = joint_names_.Unique(l.joint_name + "_z");
    const std::string lx = link_names_.Unique(l.joint_name + "_x_link");
    const std::string ly = link_names_.Unique(l.joint_name + "_y_link");
    out_ += "  <link" + Attr("name", lx) + "/>\n  <link" + Attr("name", ly) + "/>\n";
    WriteLink(i);
    auto joint = [&](const std::string& name, const Transform& origin, const std::string& from,
                     const std::string& to, const char* axis) {
      out_ += "  <joint" + Attr("name", name) + Attr("type", "continuous") + ">\n" +
              Origin(origin, "    ") + "    <parent" + Attr("link", from) + "/>\n" + "    <child" +
              Attr("link", to) + "/>\n    <axis" + Attr("xyz", axis) + "/>\n  </joint>\n";
    };
    joint(jx, l.placement, parent, lx, "1 0 0");
    joint(jy, Transform(), lx, ly, "0 1 0");
    joint(jz, Transform(), ly, l.name, "0 0 1");
    markers_ += "  <" + std::string(internal::kSphericalElement) + Attr("name", l.joint_name) +
                Attr("joints", jx + " " + jy + " " + jz) + "/>\n";
  }

  const Model& model_;
  const UrdfModel* geometry_;
  std::optional<fs::path> output_directory_;
  NameSet link_names_, joint_names_, material_names_;
  std::map<std::string, Eigen::Vector4d> materials_;
  std::string out_, markers_;
};

fs::path OutputDirectory(const std::string& path) {
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  return dir.lexically_normal();
}

}  // namespace

void internal::WriteModelFile(const std::string& path, const std::string& content) {
  WriteFileAtomically(path, content);
}

std::string UrdfString(const Model& model) { return UrdfWriter(model, nullptr, {}).Write(); }

std::string UrdfString(const UrdfModel& model) {
  return UrdfWriter(model.model, &model, {}).Write();
}

void WriteUrdf(const Model& model, const std::string& path) {
  std::string text;
  try {
    text = UrdfString(model);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  WriteFileAtomically(path, text);
}

void WriteUrdf(const UrdfModel& model, const std::string& path) {
  std::string text;
  try {
    text = UrdfWriter(model.model, &model, OutputDirectory(path)).Write();
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  WriteFileAtomically(path, text);
}

}  // namespace motid
