// The .osim writer: OpenSim 4 format that ReadOsim reads back to the same model.
#include <algorithm>
#include <cmath>
#include <map>

#include "motid/core/error.h"
#include "motid/model/osim.h"
#include "urdf_internal.h"

namespace motid {

namespace {

using internal::FormatDouble;

std::string Escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string Numbers(const std::vector<double>& x) {
  std::string out;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (k > 0) out += ' ';
    out += FormatDouble(x[k]);
  }
  return out;
}
std::string Numbers(const Vector3& v) { return Numbers(std::vector<double>{v.x(), v.y(), v.z()}); }

// X-Y-Z body-fixed angles of R (the inverse of OpenSim's orientation).
Vector3 XyzAngles(const Matrix3& R) {
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  if (std::abs(R(0, 2)) < 1.0 - 1e-12)
    return Vector3(std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0)));
  return Vector3(std::atan2(R(2, 1), R(1, 1)), b, 0.0);  // gimbal lock: put it all on x
}

// Two unit vectors completing a to an orthonormal basis.
void Complete(const Vector3& a, Vector3* b, Vector3* c) {
  const Vector3 t = std::abs(a.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  *b = a.cross(t).normalized();
  *c = a.cross(*b);
}

class Writer {
 public:
  explicit Writer(const OsimModel& m) : m_(m) {}

  std::string Write() {
    const Model& model = m_.model;
    names_.resize(model.nv());
    for (int c = 0; c < model.nv(); ++c) names_[c] = DefaultName(c);
    for (const OsimCoordinate& c : m_.coordinates) {
      if (c.index < 0 || c.index >= model.nv())
        throw Error("WriteOsim: coordinate '" + c.name + "' has index " + std::to_string(c.index));
      names_[c.index] = c.name;
      coords_[c.index] = &c;
    }
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n";
    out_ += "  <Model name=\"" + Escape(model.name()) + "\">\n    <Ground name=\"ground\" />\n";
    out_ += "    <gravity>" + Numbers(model.gravity()) + "</gravity>\n";
    out_ += "    <BodySet name=\"bodyset\">\n      <objects>\n";
    for (const Link& l : model.links()) WriteBody(l);
    out_ += "      </objects>\n    </BodySet>\n    <JointSet name=\"jointset\">\n      <objects>\n";
    for (int i = 0; i < model.num_links(); ++i) WriteJoint(i);
    out_ +=
        "      </objects>\n    </JointSet>\n    <MarkerSet name=\"markerset\">\n      <objects>\n";
    for (const OsimMarker& mk : m_.markers) {
      out_ += "        <Marker name=\"" + Escape(mk.name) + "\">\n";
      out_ +=
          "          <socket_parent_frame>/bodyset/" + Escape(mk.link) + "</socket_parent_frame>\n";
      out_ += "          <location>" + Numbers(mk.location) + "</location>\n";
      out_ += std::string("          <fixed>") + (mk.fixed ? "true" : "false") + "</fixed>\n";
      out_ += "        </Marker>\n";
    }
    out_ += "      </objects>\n    </MarkerSet>\n  </Model>\n</OpenSimDocument>\n";
    return out_;
  }

 private:
  std::string DefaultName(int c) const {
    const Link& l = m_.model.link(m_.model.link_of_coordinate(c));
    if (!l.coordinate_names.empty()) return l.coordinate_names[c - l.idx_v];
    return l.nv == 1 ? l.joint_name : l.joint_name + "_" + std::to_string(c - l.idx_v);
  }

  void WriteBody(const Link& l) {
    const SpatialInertia& I = l.inertia;
    const double m = I.mass();
    const Vector3 c = m > 0.0 ? Vector3(I.first_moment() / m) : Vector3::Zero();
    // inertia about the centre of mass: Io - m [c x]^T [c x] = Io - m (c.c E - c c^T)
    const Matrix3 Ic =
        I.inertia_origin() - m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
    out_ += "        <Body name=\"" + Escape(l.name) + "\">\n";
    out_ += "          <mass>" + FormatDouble(m) + "</mass>\n";
    out_ += "          <mass_center>" + Numbers(c) + "</mass_center>\n";
    out_ +=
        "          <inertia>" +
        Numbers(std::vector<double>{Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)}) +
        "</inertia>\n        </Body>\n";
  }

  void Coordinate(int c, const Link& l) {
    const OsimCoordinate* oc = coords_.count(c) ? coords_.at(c) : nullptr;
    out_ += "            <Coordinate name=\"" + Escape(names_[c]) + "\">\n";
    out_ += "              <default_value>" + FormatDouble(oc ? oc->default_value : 0.0) +
            "</default_value>\n";
    double lo = oc ? oc->range_min : l.limits.lower, hi = oc ? oc->range_max : l.limits.upper;
    if (!std::isfinite(lo)) lo = -1e300;
    if (!std::isfinite(hi)) hi = 1e300;
    out_ += "              <range>" + FormatDouble(lo) + " " + FormatDouble(hi) + "</range>\n";
    out_ += std::string("              <clamped>") + (oc && oc->clamped ? "true" : "false") +
            "</clamped>\n";
    out_ += std::string("              <locked>") + (oc && oc->locked ? "true" : "false") +
            "</locked>\n";
    out_ += "            </Coordinate>\n";
  }

  std::string Function(const CoupledFunction& f, const std::string& where) {
    if (f.stages.size() != 1)
      throw Error(where + ": a composed function (from a coordinate coupler) cannot be written");
    const PiecewisePolynomial& p = f.stages[0];
    std::string body;
    if (p.origin == PiecewisePolynomial::Origin::kPolynomial) {
      if (!p.breaks.empty() || p.origins[0] != 0.0)
        throw Error(where + ": a piecewise polynomial cannot be written");
      if (p.degree == 0) {
        body = "<Constant name=\"function\"><value>" + FormatDouble(p.coefficients[0]) +
               "</value></Constant>";
      } else if (p.degree == 1) {
        body = "<LinearFunction name=\"function\"><coefficients>" +
               Numbers(std::vector<double>{p.coefficients[1], p.coefficients[0]}) +
               "</coefficients></LinearFunction>";
      } else {
        body = "<PolynomialFunction name=\"function\"><coefficients>" +
               Numbers(std::vector<double>(p.coefficients.rbegin(), p.coefficients.rend())) +
               "</coefficients></PolynomialFunction>";
      }
    } else {
      const char* type = p.origin == PiecewisePolynomial::Origin::kSimmSpline
                             ? "SimmSpline"
                             : "NaturalCubicSpline";
      body = std::string("<") + type + " name=\"function\"><x>" + Numbers(p.knots_x) + "</x><y>" +
             Numbers(p.knots_y) + "</y></" + type + ">";
    }
    if (f.scale == 1.0) return body;
    return "<MultiplierFunction name=\"function\"><function>" + body + "</function><scale>" +
           FormatDouble(f.scale) + "</scale></MultiplierFunction>";
  }

  void WriteJoint(int i) {
    const Model& model = m_.model;
    const Link& l = model.link(i);
    const std::string where = "WriteOsim: joint '" + l.joint_name + "'";
    const JointType type = model.joint_type(i);
    if (type == JointType::kSpherical || type == JointType::kFree)
      throw Error(where + ": a " + std::string(JointTypeName(type)) +
                  " joint (rotation-vector coordinates) has no OpenSim joint with the same "
                  "coordinates");
    const std::string parent =
        l.parent < 0 ? std::string("/ground") : "/bodyset/" + model.link(l.parent).name;
    const bool fixed = type == JointType::kFixed;
    const char* element = fixed ? "WeldJoint" : "CustomJoint";
    const std::string frame = l.name + "_parent_offset";
    out_ += std::string("        <") + element + " name=\"" + Escape(l.joint_name) + "\">\n";
    out_ += "          <socket_parent_frame>" + Escape(frame) + "</socket_parent_frame>\n";
    out_ += "          <socket_child_frame>/bodyset/" + Escape(l.name) + "</socket_child_frame>\n";
    out_ += "          <frames>\n            <PhysicalOffsetFrame name=\"" + Escape(frame) +
            "\">\n              <socket_parent>" + Escape(parent) + "</socket_parent>\n";
    out_ += "              <translation>" + Numbers(l.placement.p) + "</translation>\n";
    out_ += "              <orientation>" + Numbers(XyzAngles(l.placement.R)) +
            "</orientation>\n            </PhysicalOffsetFrame>\n          </frames>\n";
    if (fixed) {
      out_ += "        </WeldJoint>\n";
      return;
    }
    out_ += "          <coordinates>\n";
    for (int c = l.idx_v; c < l.idx_v + l.nv; ++c) Coordinate(c, l);
    out_ += "          </coordinates>\n          <SpatialTransform>\n";
    CoupledJoint cj;
    if (const auto* coupled = std::get_if<CoupledJoint>(&l.joint)) {
      cj = *coupled;
    } else {
      const bool revolute = type == JointType::kRevolute;
      const Vector3 a = model.joint_axis(i);
      Vector3 b, c;
      Complete(a, &b, &c);
      const Vector3 rot[3] = {a, b, c}, trans[3] = {a, b, c};
      for (int k = 0; k < 3; ++k) {
        cj.axes[k] = {revolute ? rot[k] : Vector3(Vector3::Unit(k)), -1, ConstantFunction(0.0)};
        cj.axes[3 + k] = {revolute ? Vector3(Vector3::Unit(k)) : trans[k], -1,
                          ConstantFunction(0.0)};
      }
      cj.axes[revolute ? 0 : 3].coordinate = 0;
      cj.axes[revolute ? 0 : 3].function = LinearFunction(1.0, 0.0);
    }
    static const char* kAxes[6] = {"rotation1",    "rotation2",    "rotation3",
                                   "translation1", "translation2", "translation3"};
    for (int k = 0; k < 6; ++k) {
      const CoupledAxis& a = cj.axes[k];
      out_ += std::string("            <TransformAxis name=\"") + kAxes[k] + "\">\n";
      out_ += "              <coordinates>" +
              (a.coordinate < 0 ? std::string() : Escape(names_[l.idx_v + a.coordinate])) +
              "</coordinates>\n";
      out_ += "              <axis>" + Numbers(a.axis) + "</axis>\n";
      const CoupledFunction f = a.coordinate < 0 ? ConstantFunction(a.function(0.0)) : a.function;
      out_ += "              " + Function(f, where + " " + kAxes[k]) + "\n";
      out_ += "            </TransformAxis>\n";
    }
    out_ += "          </SpatialTransform>\n        </CustomJoint>\n";
  }

  const OsimModel& m_;
  std::vector<std::string> names_;
  std::map<int, const OsimCoordinate*> coords_;
  std::string out_;
};

}  // namespace

std::string OsimString(const OsimModel& model) { return Writer(model).Write(); }

void WriteOsim(const OsimModel& model, const std::filesystem::path& path) {
  internal::WriteModelFile(path.string(), OsimString(model));
}

}  // namespace motid
