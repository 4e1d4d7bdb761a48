// The .osim reader: OpenSim 4 (Version 40000: JointSet, offset frames), 3.x/2.x (20302: joints
// nested in bodies) and 1.9 (10901). TinyXML (private to motid_model, as for URDF).
#include "motid/model/osim.h"

#include <tinyxml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "motid/core/error.h"
#include "osim_internal.h"
#include "urdf_internal.h"

namespace motid {

namespace {

using internal::OsimDocument;

// One joint of the document, before the tree is built.
struct JointSpec {
  std::string name;
  std::string parent_body, child_body;
  Transform parent_frame;  // P in the parent body
  Transform child_frame;   // C in the child body
  CoupledJoint axes;       // every joint as a spatial transform; simplified later
  int num_axes_used = 0;
  bool fixed = false;
  std::vector<OsimCoordinate> coordinates;
  std::vector<bool> prescribed;
  int line = 0;
};

struct BodySpec {
  std::string name;
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3 inertia = Matrix3::Zero();  // about the centre of mass, body axes
};

// X-Y-Z body-fixed rotations (OpenSim's orientation of frames).
Matrix3 BodyFixedXyz(const Vector3& a) {
  return (Eigen::AngleAxisd(a.x(), Vector3::UnitX()) * Eigen::AngleAxisd(a.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(a.z(), Vector3::UnitZ()))
      .toRotationMatrix();
}

// The coupled-joint axes of OpenSim's fixed-form joints.
void SetAxis(CoupledJoint* j, int k, const Vector3& axis, int coordinate) {
  j->axes[k].axis = axis;
  j->axes[k].coordinate = coordinate;
  j->axes[k].function = coordinate < 0 ? ConstantFunction(0.0) : LinearFunction(1.0, 0.0);
}

CoupledJoint StandardJoint(const std::string& type, int* n) {
  CoupledJoint j;
  const Vector3 X = Vector3::UnitX(), Y = Vector3::UnitY(), Z = Vector3::UnitZ();
  for (int k = 0; k < 6; ++k) SetAxis(&j, k, k % 3 == 0 ? X : (k % 3 == 1 ? Y : Z), -1);
  if (type == "PinJoint") {
    SetAxis(&j, 0, Z, 0), SetAxis(&j, 2, X, -1);
    *n = 1;
  } else if (type == "SliderJoint") {
    SetAxis(&j, 3, X, 0);
    *n = 1;
  } else if (type == "UniversalJoint") {
    SetAxis(&j, 0, X, 0), SetAxis(&j, 1, Y, 1);
    *n = 2;
  } else if (type == "BallJoint") {
    SetAxis(&j, 0, X, 0), SetAxis(&j, 1, Y, 1), SetAxis(&j, 2, Z, 2);
    *n = 3;
  } else if (type == "FreeJoint") {
    SetAxis(&j, 0, X, 0), SetAxis(&j, 1, Y, 1), SetAxis(&j, 2, Z, 2);
    SetAxis(&j, 3, X, 3), SetAxis(&j, 4, Y, 4), SetAxis(&j, 5, Z, 5);
    *n = 6;
  } else {  // WeldJoint
    *n = 0;
  }
  j.num_coordinates = std::max(1, *n);
  return j;
}

bool IsZeroConstant(const CoupledFunction& f) {
  if (f.stages.size() != 1 || f.stages[0].degree != 0) return false;
  for (double c : f.stages[0].coefficients)
    if (c * f.scale != 0.0) return false;
  return true;
}
bool IsIdentity(const CoupledFunction& f) {
  if (f.stages.size() != 1 || f.stages[0].degree != 1 || !f.stages[0].breaks.empty()) return false;
  const PiecewisePolynomial& p = f.stages[0];
  return p.origins[0] == 0.0 && p.coefficients[0] == 0.0 && p.coefficients[1] * f.scale == 1.0;
}

// The simplest Joint for a spatial transform: revolute, prismatic or fixed where it is one.
Joint Simplified(const CoupledJoint& j, int n) {
  if (n == 0) return FixedJoint{};
  if (n != 1) return j;
  int moving = -1;
  for (int k = 0; k < 6; ++k) {
    if (j.axes[k].coordinate >= 0) {
      if (moving >= 0 || !IsIdentity(j.axes[k].function)) return j;
      moving = k;
    } else if (!IsZeroConstant(j.axes[k].function)) {
      return j;
    }
  }
  if (moving < 0) return j;  // the coordinate drives no axis: keep the joint as it is
  if (moving < 3) return RevoluteJoint{j.axes[moving].axis};
  return PrismaticJoint{j.axes[moving].axis};
}

// Removes prescribed coordinates (they become constants at their default value) and renumbers.
void EliminatePrescribed(JointSpec* js) {
  std::vector<int> new_index(js->coordinates.size(), -1);
  std::vector<OsimCoordinate> kept;
  for (std::size_t c = 0; c < js->coordinates.size(); ++c) {
    if (js->prescribed[c]) continue;
    new_index[c] = static_cast<int>(kept.size());
    kept.push_back(js->coordinates[c]);
  }
  for (CoupledAxis& a : js->axes.axes) {
    if (a.coordinate < 0) continue;
    const int c = a.coordinate;
    if (new_index[c] < 0) {
      a.function = ConstantFunction(a.function(js->coordinates[c].default_value));
      a.coordinate = -1;
    } else {
      a.coordinate = new_index[c];
    }
  }
  js->coordinates = kept;
  js->axes.num_coordinates = std::max<int>(1, static_cast<int>(kept.size()));
}

}  // namespace

namespace internal {

std::string OsimDocument::At(const TiXmlElement* e) const {
  std::string s = file + ":" + std::to_string(e->Row()) + ": <" + e->Value() + ">";
  if (const char* n = e->Attribute("name")) s += " '" + std::string(n) + "'";
  return s;
}

const TiXmlElement* OsimDocument::Child(const TiXmlElement* e, const char* name) const {
  return e->FirstChildElement(name);
}

std::string OsimDocument::Attr(const TiXmlElement* e, const char* name) const {
  const char* v = e->Attribute(name);
  return v ? std::string(v) : std::string();
}

std::string OsimDocument::Text(const TiXmlElement* e, const char* name,
                               const std::string& fallback) const {
  const TiXmlElement* c = e->FirstChildElement(name);
  if (c == nullptr || c->GetText() == nullptr) return fallback;
  std::string s = c->GetText();
  const auto b = s.find_first_not_of(" \t\r\n"), t = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, t - b + 1);
}

std::vector<double> OsimDocument::Numbers(const TiXmlElement* e, const char* name,
                                          int expected) const {
  const TiXmlElement* c = e->FirstChildElement(name);
  std::vector<double> out;
  if (c == nullptr) {
    if (expected > 0) throw Error(At(e) + ": missing <" + name + ">");
    return out;
  }
  std::istringstream in(c->GetText() ? c->GetText() : "");
  std::string tok;
  while (in >> tok) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw Error(At(c) + ": '" + tok + "' is not a number");
    }
  }
  if (expected >= 0 && static_cast<int>(out.size()) != expected)
    throw Error(At(c) + ": expected " + std::to_string(expected) + " numbers, got " +
                std::to_string(out.size()));
  return out;
}

double OsimDocument::Number(const TiXmlElement* e, const char* name, double fallback) const {
  if (e->FirstChildElement(name) == nullptr) return fallback;
  return Numbers(e, name, 1)[0];
}

bool OsimDocument::Bool(const TiXmlElement* e, const char* name) const {
  const std::string t = Text(e, name, "false");
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0" || t.empty()) return false;
  throw Error(At(e->FirstChildElement(name)) + ": '" + t + "' is not true or false");
}

Vector3 OsimDocument::Vec3(const TiXmlElement* e, const char* name) const {
  if (e->FirstChildElement(name) == nullptr) return Vector3::Zero();
  const std::vector<double> v = Numbers(e, name, 3);
  return Vector3(v[0], v[1], v[2]);
}

CoupledFunction OsimDocument::Function(const TiXmlElement* e) const {
  const std::string type = e->Value();
  try {
    if (type == "function") {  // wrapper of older files
      const TiXmlElement* c = e->FirstChildElement();
      if (c == nullptr) throw Error(At(e) + ": empty function");
      return Function(c);
    }
    if (type == "Constant") return ConstantFunction(Number(e, "value", 0.0));
    if (type == "LinearFunction") {
      const std::vector<double> c = Numbers(e, "coefficients", 2);
      return LinearFunction(c[0], c[1]);
    }
    if (type == "PolynomialFunction") return PolynomialFunction(Numbers(e, "coefficients", -1));
    if (type == "SimmSpline") return SimmSpline(Numbers(e, "x", -1), Numbers(e, "y", -1));
    if (type == "NaturalCubicSpline")
      return NaturalCubicSpline(Numbers(e, "x", -1), Numbers(e, "y", -1));
    if (type == "MultiplierFunction") {
      const TiXmlElement* f = e->FirstChildElement("function");
      if (f == nullptr) throw Error(At(e) + ": missing <function>");
      return Multiplied(Function(f), Number(e, "scale", 1.0));
    }
  } catch (const Error& err) {
    const std::string what = err.what();
    if (what.rfind(file, 0) == 0) throw;
    throw Error(At(e) + ": " + what);
  }
  throw Error(At(e) + ": unsupported function type '" + type + "'");
}

}  // namespace internal

namespace {

// OpenSim 4: BodySet, JointSet with frames, MarkerSet.
class Reader {
 public:
  Reader(const OsimDocument& doc, const TiXmlElement* model) : doc_(doc), model_(model) {}

  OsimModel Read(int version) {
    OsimModel out;
    out.version = version;
    ReadBodies();
    if (version >= 40000) {
      ReadJointSet();
    } else {
      for (const TiXmlElement* b : bodies_el_) ReadNestedJoint(b);
    }
    ReadCouplers(&out);
    for (JointSpec& j : joints_) EliminatePrescribed(&j);
    Build(&out);
    ReadMarkers(&out);
    for (const TiXmlElement* e = model_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string v = e->Value();
      static const std::set<std::string> kIgnored = {"ForceSet",           "ControllerSet",
                                                     "ContactGeometrySet", "ProbeSet",
                                                     "ComponentSet",       "ContactGeometrySet"};
      if (!kIgnored.count(v)) continue;
      const TiXmlElement* objects = e->FirstChildElement("objects");
      int count = 0;
      if (objects)
        for (const TiXmlElement* o = objects->FirstChildElement(); o; o = o->NextSiblingElement())
          ++count;
      if (count > 0)
        out.ignored.push_back(doc_.At(e) + ": " + std::to_string(count) +
                              " element(s) ignored (not part of the kinematic tree)");
    }
    return out;
  }

 private:
  static std::string Leaf(const std::string& path) {
    const auto s = path.find_last_of('/');
    return s == std::string::npos ? path : path.substr(s + 1);
  }

  void ReadBodies() {
    const TiXmlElement* set = model_->FirstChildElement("BodySet");
    if (set == nullptr) throw Error(doc_.At(model_) + ": missing <BodySet>");
    const TiXmlElement* objects = set->FirstChildElement("objects");
    if (objects == nullptr) return;
    for (const TiXmlElement* b = objects->FirstChildElement("Body"); b;
         b = b->NextSiblingElement("Body")) {
      BodySpec s;
      const char* name = b->Attribute("name");
      if (name == nullptr) throw Error(doc_.At(b) + ": body without a name");
      s.name = name;
      s.mass = doc_.Number(b, "mass", 0.0);
      s.com = doc_.Vec3(b, "mass_center");
      if (b->FirstChildElement("inertia")) {
        const std::vector<double> I = doc_.Numbers(b, "inertia", 6);
        s.inertia << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
      } else {
        const double xx = doc_.Number(b, "inertia_xx", 0), yy = doc_.Number(b, "inertia_yy", 0),
                     zz = doc_.Number(b, "inertia_zz", 0), xy = doc_.Number(b, "inertia_xy", 0),
                     xz = doc_.Number(b, "inertia_xz", 0), yz = doc_.Number(b, "inertia_yz", 0);
        s.inertia << xx, xy, xz, xy, yy, yz, xz, yz, zz;
      }
      if (!(s.mass >= 0.0)) throw Error(doc_.At(b) + ": negative mass");
      bodies_[s.name] = s;
      body_order_.push_back(s.name);
      bodies_el_.push_back(b);
    }
  }

  // <coordinates> (4.0) or <CoordinateSet><objects> (3.x and older) of a joint.
  void ReadCoordinates(const TiXmlElement* joint, JointSpec* js) {
    const TiXmlElement* list = joint->FirstChildElement("coordinates");
    if (list == nullptr) {
      if (const TiXmlElement* cs = joint->FirstChildElement("CoordinateSet"))
        list = cs->FirstChildElement("objects");
    }
    if (list == nullptr) return;
    for (const TiXmlElement* c = list->FirstChildElement("Coordinate"); c;
         c = c->NextSiblingElement("Coordinate")) {
      OsimCoordinate oc;
      const char* name = c->Attribute("name");
      if (name == nullptr) throw Error(doc_.At(c) + ": coordinate without a name");
      oc.name = name;
      // Axes list their coordinates separated by blanks: a name with a blank or empty could
      // not be named there (and would not read back from a written model).
      if (oc.name.empty() || oc.name.find_first_of(" \t\r\n") != std::string::npos)
        throw Error(doc_.At(c) + ": coordinate name '" + oc.name + "' is empty or holds a blank");
      oc.default_value = doc_.Number(c, "default_value", 0.0);
      const std::vector<double> r = doc_.Numbers(c, "range", -1);
      if (r.size() == 2) oc.range_min = r[0], oc.range_max = r[1];
      oc.locked = doc_.Bool(c, "locked");
      oc.clamped = doc_.Bool(c, "clamped");
      js->coordinates.push_back(oc);
      js->prescribed.push_back(doc_.Bool(c, "prescribed"));
    }
  }

  int CoordinateIndex(const JointSpec& js, const std::string& name, const TiXmlElement* at) {
    for (std::size_t c = 0; c < js.coordinates.size(); ++c)
      if (js.coordinates[c].name == name) return static_cast<int>(c);
    throw Error(doc_.At(at) + ": coordinate '" + name + "' is not one of joint '" + js.name + "'");
  }

  // The joint type element's transform part: SpatialTransform of a CustomJoint, or a standard
  // joint's fixed form.
  void ReadMotion(const TiXmlElement* j, JointSpec* js) {
    const std::string type = j->Value();
    if (j->FirstChildElement("reverse") && doc_.Bool(j, "reverse"))
      throw Error(doc_.At(j) + ": reversed joints (<reverse>true</reverse>) are not supported");
    static const std::set<std::string> kStandard = {"PinJoint",  "SliderJoint", "WeldJoint",
                                                    "BallJoint", "FreeJoint",   "UniversalJoint"};
    if (kStandard.count(type)) {
      int n = 0;
      js->axes = StandardJoint(type, &n);
      if (static_cast<int>(js->coordinates.size()) != n)
        throw Error(doc_.At(j) + ": a " + type + " needs " + std::to_string(n) +
                    " coordinates, found " + std::to_string(js->coordinates.size()));
      return;
    }
    if (type != "CustomJoint") throw Error(doc_.At(j) + ": unsupported joint type '" + type + "'");
    const TiXmlElement* st = j->FirstChildElement("SpatialTransform");
    if (st == nullptr) throw Error(doc_.At(j) + ": missing <SpatialTransform>");
    static const char* kAxes[6] = {"rotation1",    "rotation2",    "rotation3",
                                   "translation1", "translation2", "translation3"};
    CoupledJoint cj;
    cj.num_coordinates = std::max<int>(1, static_cast<int>(js->coordinates.size()));
    for (int k = 0; k < 6; ++k)
      SetAxis(&cj, k,
              k % 3 == 0   ? Vector3::UnitX()
              : k % 3 == 1 ? Vector3::UnitY()
                           : Vector3::UnitZ(),
              -1);
    for (const TiXmlElement* ax = st->FirstChildElement("TransformAxis"); ax;
         ax = ax->NextSiblingElement("TransformAxis")) {
      const char* an = ax->Attribute("name");
      int k = -1;
      for (int i = 0; i < 6; ++i)
        if (an && std::string(an) == kAxes[i]) k = i;
      if (k < 0) throw Error(doc_.At(ax) + ": expected rotation1..3 or translation1..3");
      CoupledAxis& a = cj.axes[k];
      const Vector3 dir = doc_.Vec3(ax, "axis");
      if (!(dir.norm() > 1e-12)) throw Error(doc_.At(ax) + ": zero axis");
      a.axis = dir.normalized();
      std::istringstream names(doc_.Text(ax, "coordinates", ""));
      std::vector<std::string> cs;
      for (std::string s; names >> s;) cs.push_back(s);
      if (cs.size() > 1)
        throw Error(doc_.At(ax) + ": an axis driven by more than one coordinate is not supported");
      a.coordinate = cs.empty() ? -1 : CoordinateIndex(*js, cs[0], ax);
      // The function: the child element named "function", or a <function> wrapper.
      const TiXmlElement* f = nullptr;
      for (const TiXmlElement* c = ax->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const char* cn = c->Attribute("name");
        if (std::string(c->Value()) == "function" || (cn && std::string(cn) == "function")) f = c;
      }
      a.function = f ? doc_.Function(f)
                     : (a.coordinate < 0 ? ConstantFunction(0.0) : LinearFunction(1.0, 0.0));
    }
    js->axes = cj;
  }

  // A body-or-frame reference of a 4.0 joint: one of the joint's <frames>, or a body / ground.
  void ResolveFrame(const TiXmlElement* j, const std::string& ref, std::string* body,
                    Transform* X) {
    const std::string leaf = Leaf(ref);
    if (const TiXmlElement* frames = j->FirstChildElement("frames")) {
      for (const TiXmlElement* f = frames->FirstChildElement(); f; f = f->NextSiblingElement()) {
        const char* n = f->Attribute("name");
        if (n == nullptr || leaf != n) continue;
        std::string parent_body;
        Transform parent_X;
        const std::string parent_ref = doc_.Text(f, "socket_parent", "");
        if (parent_ref.empty()) throw Error(doc_.At(f) + ": missing <socket_parent>");
        if (Leaf(parent_ref) == leaf) throw Error(doc_.At(f) + ": frame is its own parent");
        ResolveFrame(j, parent_ref, &parent_body, &parent_X);
        *body = parent_body;
        *X = parent_X *
             Transform(BodyFixedXyz(doc_.Vec3(f, "orientation")), doc_.Vec3(f, "translation"));
        return;
      }
    }
    if (leaf == "ground" || bodies_.count(leaf)) {
      *body = leaf;
      *X = Transform();
      return;
    }
    throw Error(doc_.At(j) + ": frame '" + ref + "' is neither a body nor one of its frames");
  }

  void ReadJointSet() {
    const TiXmlElement* set = model_->FirstChildElement("JointSet");
    if (set == nullptr) return;
    const TiXmlElement* objects = set->FirstChildElement("objects");
    if (objects == nullptr) return;
    for (const TiXmlElement* j = objects->FirstChildElement(); j; j = j->NextSiblingElement()) {
      JointSpec js;
      js.name = j->Attribute("name") ? j->Attribute("name") : "";
      js.line = j->Row();
      if (js.name.empty()) throw Error(doc_.At(j) + ": joint without a name");
      ReadCoordinates(j, &js);
      ReadMotion(j, &js);
      ResolveFrame(j, doc_.Text(j, "socket_parent_frame", ""), &js.parent_body, &js.parent_frame);
      ResolveFrame(j, doc_.Text(j, "socket_child_frame", ""), &js.child_body, &js.child_frame);
      joints_.push_back(js);
    }
  }

  // 3.x / 2.x / 1.9: <Body><Joint><CustomJoint> with parent_body, location_in_parent,
  // orientation_in_parent, location, orientation.
  void ReadNestedJoint(const TiXmlElement* body) {
    const TiXmlElement* wrap = body->FirstChildElement("Joint");
    if (wrap == nullptr) return;
    const TiXmlElement* j = wrap->FirstChildElement();
    if (j == nullptr) return;
    JointSpec js;
    js.name = j->Attribute("name") ? j->Attribute("name") : "";
    js.line = j->Row();
    if (js.name.empty()) js.name = std::string(body->Attribute("name")) + "_joint";
    ReadCoordinates(j, &js);
    ReadMotion(j, &js);
    js.parent_body = doc_.Text(j, "parent_body", "");
    if (js.parent_body.empty()) throw Error(doc_.At(j) + ": missing <parent_body>");
    js.child_body = body->Attribute("name");
    js.parent_frame = Transform(BodyFixedXyz(doc_.Vec3(j, "orientation_in_parent")),
                                doc_.Vec3(j, "location_in_parent"));
    js.child_frame = Transform(BodyFixedXyz(doc_.Vec3(j, "orientation")), doc_.Vec3(j, "location"));
    joints_.push_back(js);
  }

  // CoordinateCouplerConstraint: a dependent coordinate as a function of an independent one of
  // the same joint is eliminated into that joint's axis functions.
  void ReadCouplers(OsimModel* out) {
    const TiXmlElement* set = model_->FirstChildElement("ConstraintSet");
    if (set == nullptr) return;
    const TiXmlElement* objects = set->FirstChildElement("objects");
    if (objects == nullptr) return;
    for (const TiXmlElement* c = objects->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string type = c->Value();
      if (type != "CoordinateCouplerConstraint") {
        out->ignored.push_back(doc_.At(c) + ": constraint ignored");
        continue;
      }
      if (c->FirstChildElement("isDisabled") && doc_.Bool(c, "isDisabled")) continue;
      const std::string dep = doc_.Text(c, "dependent_coordinate_name", "");
      std::istringstream in(doc_.Text(c, "independent_coordinate_names", ""));
      std::vector<std::string> indep;
      for (std::string s; in >> s;) indep.push_back(s);
      const TiXmlElement* f = c->FirstChildElement("coupled_coordinates_function");
      if (dep.empty() || indep.size() != 1 || f == nullptr || f->FirstChildElement() == nullptr)
        throw Error(doc_.At(c) +
                    ": needs one dependent, one independent coordinate and a "
                    "coupled_coordinates_function");
      const CoupledFunction g = doc_.Function(f->FirstChildElement());
      bool done = false;
      for (JointSpec& js : joints_) {
        int d = -1, i = -1;
        for (std::size_t k = 0; k < js.coordinates.size(); ++k) {
          if (js.coordinates[k].name == dep) d = static_cast<int>(k);
          if (js.coordinates[k].name == indep[0]) i = static_cast<int>(k);
        }
        if (d < 0) continue;
        if (i < 0)
          throw Error(doc_.At(c) + ": coordinate '" + dep + "' depends on '" + indep[0] +
                      "' of another joint, which cannot be eliminated into joint '" + js.name +
                      "'");
        for (CoupledAxis& a : js.axes.axes) {
          if (a.coordinate != d) continue;
          a.function = Composed(a.function, g);
          a.coordinate = i;
        }
        js.coordinates.erase(js.coordinates.begin() + d);
        js.prescribed.erase(js.prescribed.begin() + d);
        for (CoupledAxis& a : js.axes.axes)
          if (a.coordinate > d) --a.coordinate;
        js.axes.num_coordinates = std::max<int>(1, static_cast<int>(js.coordinates.size()));
        done = true;
      }
      if (!done) throw Error(doc_.At(c) + ": no joint has coordinate '" + dep + "'");
    }
  }

  // Depth-first from ground, children in document order of their joints.
  void Build(OsimModel* out) {
    std::string name = doc_.Attr(model_, "name");
    ModelBuilder b(name.empty() ? "osim" : name);
    const std::vector<double> g = doc_.Numbers(model_, "gravity", -1);
    b.SetGravity(g.size() == 3 ? Vector3(g[0], g[1], g[2]) : Vector3(0.0, -9.80665, 0.0));
    std::map<std::string, Transform> link_frame;  // body -> its link frame C in the body
    link_frame["ground"] = Transform();
    std::set<std::string> placed = {"ground"};
    std::set<std::string> seen_children;
    for (const JointSpec& j : joints_)
      if (!seen_children.insert(j.child_body).second)
        throw Error(doc_.file + ":" + std::to_string(j.line) + ": body '" + j.child_body +
                    "' is the child of two joints (closed loops are not supported)");
    std::function<void(const std::string&)> visit = [&](const std::string& parent) {
      for (const JointSpec& j : joints_) {
        if (j.parent_body != parent) continue;
        if (!bodies_.count(j.child_body))
          throw Error(doc_.file + ":" + std::to_string(j.line) + ": joint '" + j.name +
                      "' has no child body '" + j.child_body + "'");
        const Transform& Cp = link_frame.at(parent);
        Transform placement = Cp.Inverse() * j.parent_frame;
        const int n = static_cast<int>(j.coordinates.size());
        if (n == 0) {  // welded, or every coordinate prescribed: the constant transform
          const double zero[6] = {};
          placement = placement * CoupledJointTransform(j.axes, zero);
        }
        const BodySpec& body = bodies_.at(j.child_body);
        const Transform Cinv = j.child_frame.Inverse();  // body -> link frame
        const SpatialInertia inertia(body.mass, Cinv.R * body.com + Cinv.p,
                                     Cinv.R * body.inertia * Cinv.R.transpose());
        const Joint joint = Simplified(j.axes, n);
        const int link = b.AddLink(j.child_body, parent == "ground" ? std::string_view() : parent,
                                   joint, placement, inertia, j.name);
        (void)link;
        for (const OsimCoordinate& c : j.coordinates) out->coordinates.push_back(c);
        link_frame[j.child_body] = j.child_frame;
        if (!placed.insert(j.child_body).second)
          throw Error(doc_.file + ": body '" + j.child_body + "' placed twice");
        visit(j.child_body);
      }
    };
    visit("ground");
    for (const std::string& bn : body_order_)
      if (!placed.count(bn) && bn != "ground")
        throw Error(doc_.file + ": body '" + bn + "' is not connected to ground by joints");
    out->model = b.Finalize();
    for (std::size_t c = 0; c < out->coordinates.size(); ++c)
      out->coordinates[c].index = static_cast<int>(c);
    link_frames_ = link_frame;
  }

  void ReadMarkers(OsimModel* out) {
    const TiXmlElement* set = model_->FirstChildElement("MarkerSet");
    if (set == nullptr) return;
    const TiXmlElement* objects = set->FirstChildElement("objects");
    if (objects == nullptr) return;
    for (const TiXmlElement* m = objects->FirstChildElement("Marker"); m;
         m = m->NextSiblingElement("Marker")) {
      OsimMarker om;
      om.name = doc_.Attr(m, "name");
      std::string body = Leaf(doc_.Text(m, "socket_parent_frame", ""));
      if (body.empty()) body = doc_.Text(m, "body", "");
      if (body == "ground") {  // no link to carry it
        out->ignored.push_back(doc_.At(m) + ": marker fixed to ground ignored");
        continue;
      }
      if (!link_frames_.count(body)) throw Error(doc_.At(m) + ": no body '" + body + "'");
      const Transform Cinv = link_frames_.at(body).Inverse();
      om.link = body;
      om.location = Cinv.R * doc_.Vec3(m, "location") + Cinv.p;
      om.fixed = doc_.Bool(m, "fixed");
      out->markers.push_back(om);
    }
  }

  const OsimDocument& doc_;
  const TiXmlElement* model_;
  std::map<std::string, BodySpec> bodies_;
  std::vector<std::string> body_order_;
  std::vector<const TiXmlElement*> bodies_el_;
  std::vector<JointSpec> joints_;
  std::map<std::string, Transform> link_frames_;
};

}  // namespace

OsimModel ParseOsim(const std::string& xml, const std::string& display_name) {
  internal::CheckXmlEncoding(xml, display_name, "an .osim file");
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw Error(display_name + ":" + std::to_string(doc.ErrorRow()) + ": " + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Value()) != "OpenSimDocument")
    throw Error(display_name + ": not an OpenSim document (no <OpenSimDocument>)");
  OsimDocument d{display_name};
  const char* v = root->Attribute("Version");
  const int version = v ? std::atoi(v) : 0;
  const TiXmlElement* model = root->FirstChildElement("Model");
  if (model == nullptr) throw Error(d.At(root) + ": missing <Model>");
  return Reader(d, model).Read(version);
}

OsimModel ReadOsim(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseOsim(ss.str(), path.string());
}

std::vector<bool> AngularCoordinates(const Model& model) {
  std::vector<bool> angular(model.nv(), false);
  for (const Link& l : model.links()) {
    switch (TypeOf(l.joint)) {
      case JointType::kFixed:
      case JointType::kPrismatic:
        break;
      case JointType::kRevolute:
      case JointType::kSpherical:
        for (int k = 0; k < l.nv; ++k) angular[l.idx_v + k] = true;
        break;
      case JointType::kFree:
        for (int k = 3; k < 6; ++k) angular[l.idx_v + k] = true;
        break;
      case JointType::kCoupled: {
        const CoupledJoint& c = std::get<CoupledJoint>(l.joint);
        for (int k = 0; k < 3; ++k)
          if (c.axes[k].coordinate >= 0) angular[l.idx_v + c.axes[k].coordinate] = true;
        break;
      }
    }
  }
  return angular;
}

VectorX DefaultCoordinates(const OsimModel& model) {
  VectorX q = VectorX::Zero(model.model.nv());
  for (const OsimCoordinate& c : model.coordinates) q[c.index] = c.default_value;
  return q;
}

}  // namespace motid
