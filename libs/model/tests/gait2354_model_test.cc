// The bundled human skeleton data/models/gait2354.urdf (+ gait2354_markers.yaml) against OpenSim's
// gait2354 model. The reference is a forward kinematics of the .osim written here, independently of
// tools/osim2urdf, with OpenSim's CustomJoint semantics (docs/skeleton.md): body-fixed rotations
// R = R1 R2 R3, translations in the parent offset frame, SimmSpline knee translations. It is first
// checked against the marker positions OpenSim itself stored for the subject01 static pose.
// Tests that need ../shared skip with a message when it is absent.
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/io/marker_set.h"
#include "motid/model/urdf.h"
#include "motid/spatial/so3.h"

#include "motid/testing/shared_data.h"

namespace motid {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr char kSubject01[] = "data/mocap/opensim-gait2354-subject01";

const std::string kUrdf = std::string(MOTID_DATA_DIR) + "/models/gait2354.urdf";
const std::string kMarkers = std::string(MOTID_DATA_DIR) + "/models/gait2354_markers.yaml";

// ---- an independent OpenSim forward kinematics ----

std::vector<double> Numbers(const TiXmlElement* e, const char* child) {
  const TiXmlElement* c = e ? e->FirstChildElement(child) : nullptr;
  std::vector<double> out;
  if (!c || !c->GetText()) return out;
  std::istringstream in(c->GetText());
  for (double x; in >> x;) out.push_back(x);
  return out;
}

std::string Text(const TiXmlElement* e, const char* child) {
  const TiXmlElement* c = e ? e->FirstChildElement(child) : nullptr;
  if (!c || !c->GetText()) return {};
  std::string s = c->GetText();
  const auto b = s.find_first_not_of(" \t\n");
  const auto f = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? std::string() : s.substr(b, f - b + 1);
}

Vector3 Vec(const std::vector<double>& v) { return Vector3(v.at(0), v.at(1), v.at(2)); }

Matrix3 AxisRotation(const Vector3& axis, double angle) {
  return ExpSO3(axis.normalized() * angle);
}

// Forsythe-Malcolm-Moler natural cubic spline, linear beyond the end knots (OpenSim SimmSpline).
class Spline {
 public:
  Spline(std::vector<double> knots, std::vector<double> values)
      : x_(std::move(knots)), y_(std::move(values)) {
    const int n = static_cast<int>(x_.size());
    b_.assign(n, 0.0);
    c_.assign(n, 0.0);
    d_.assign(n, 0.0);
    if (n < 3) {
      b_[0] = b_[n - 1] = (y_[n - 1] - y_[0]) / (x_[n - 1] - x_[0]);
      return;
    }
    const int m = n - 1;
    std::vector<double>&b = b_, &c = c_, &d = d_;
    const std::vector<double>&x = x_, &y = y_;
    d[0] = x[1] - x[0];
    c[1] = (y[1] - y[0]) / d[0];
    for (int i = 1; i < m; ++i) {
      d[i] = x[i + 1] - x[i];
      b[i] = 2.0 * (d[i - 1] + d[i]);
      c[i + 1] = (y[i + 1] - y[i]) / d[i];
      c[i] = c[i + 1] - c[i];
    }
    b[0] = -d[0];
    b[m] = -d[n - 2];
    c[0] = c[m] = 0.0;
    if (n > 3) {
      c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
      c[m] = c[n - 2] / (x[m] - x[n - 3]) - c[n - 3] / (x[n - 2] - x[n - 4]);
      c[0] = c[0] * d[0] * d[0] / (x[3] - x[0]);
      c[m] = -c[m] * d[n - 2] * d[n - 2] / (x[m] - x[n - 4]);
    }
    for (int i = 1; i < n; ++i) {
      const double t = d[i - 1] / b[i - 1];
      b[i] -= t * d[i - 1];
      c[i] -= t * c[i - 1];
    }
    c[m] /= b[m];
    for (int i = n - 2; i >= 0; --i) c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
    b[m] = (y[m] - y[n - 2]) / d[n - 2] + d[n - 2] * (c[n - 2] + 2.0 * c[m]);
    for (int i = 0; i < m; ++i) {
      b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
      d[i] = (c[i + 1] - c[i]) / d[i];
      c[i] = 3.0 * c[i];
    }
    c[m] = 3.0 * c[m];
    d[m] = d[n - 2];
  }
  double operator()(double t) const {
    const std::size_t n = x_.size();
    if (t <= x_[0]) return y_[0] + b_[0] * (t - x_[0]);
    if (t >= x_[n - 1]) return y_[n - 1] + b_[n - 1] * (t - x_[n - 1]);
    std::size_t i = 0;
    while (t >= x_[i + 1]) ++i;
    const double dx = t - x_[i];
    return y_[i] + dx * (b_[i] + dx * (c_[i] + dx * d_[i]));
  }

 private:
  std::vector<double> x_, y_, b_, c_, d_;
};

// f(q) of a TransformAxis: Constant, LinearFunction, SimmSpline, MultiplierFunction.
struct Function {
  enum class Kind { kConstant, kLinear, kSpline } kind = Kind::kConstant;
  double a = 0.0, b = 0.0, scale = 1.0;
  std::optional<Spline> spline;
  double operator()(double q) const {
    switch (kind) {
      case Kind::kConstant:
        return scale * a;
      case Kind::kLinear:
        return scale * (a * q + b);
      case Kind::kSpline:
        return scale * (*spline)(q);
    }
    return 0.0;
  }
};

Function ParseFunction(const TiXmlElement* e) {
  Function f;
  const std::string tag = e->Value();
  if (tag == "MultiplierFunction") {
    const double scale = Numbers(e, "scale").at(0);
    f = ParseFunction(e->FirstChildElement("function")->FirstChildElement());
    f.scale *= scale;
  } else if (tag == "Constant") {
    f.a = Numbers(e, "value").at(0);
  } else if (tag == "LinearFunction") {
    const std::vector<double> c = Numbers(e, "coefficients");
    f.kind = Function::Kind::kLinear;
    f.a = c.at(0);
    f.b = c.at(1);
  } else if (tag == "SimmSpline") {
    f.kind = Function::Kind::kSpline;
    f.spline.emplace(Numbers(e, "x"), Numbers(e, "y"));
  } else {
    ADD_FAILURE() << "unexpected function " << tag;
  }
  return f;
}

struct OsimAxis {
  std::string coordinate;  // empty: constant
  Vector3 axis;
  Function f;
};

struct OsimJoint {
  std::string name, parent, child;
  Transform parent_offset, child_offset;
  std::vector<OsimAxis> rotations, translations;
};

struct OsimMarker {
  std::string name, body;
  Vector3 location;
};

struct OsimModel {
  std::vector<OsimJoint> joints;  // parents before children, as in gait2354
  std::map<std::string, std::pair<double, double>> ranges;
  std::vector<OsimMarker> markers;

  /// Body poses in the ground frame for the coordinate values `q` (missing ones are 0).
  std::map<std::string, Transform> BodyPoses(const std::map<std::string, double>& q) const {
    std::map<std::string, Transform> pose{{"ground", Transform()}};
    const auto value = [&](const std::string& c) {
      const auto it = q.find(c);
      return it == q.end() ? 0.0 : it->second;
    };
    for (const OsimJoint& j : joints) {
      Matrix3 R = Matrix3::Identity();
      for (const OsimAxis& a : j.rotations) R = R * AxisRotation(a.axis, a.f(value(a.coordinate)));
      Vector3 p = Vector3::Zero();
      for (const OsimAxis& a : j.translations) p += a.axis.normalized() * a.f(value(a.coordinate));
      pose[j.child] =
          pose.at(j.parent) * j.parent_offset * Transform(R, p) * j.child_offset.Inverse();
    }
    return pose;
  }

  std::map<std::string, Vector3> MarkerPositions(const std::map<std::string, double>& q) const {
    const std::map<std::string, Transform> pose = BodyPoses(q);
    std::map<std::string, Vector3> out;
    for (const OsimMarker& m : markers) {
      const Transform& X = pose.at(m.body);
      out[m.name] = X.R * m.location + X.p;
    }
    return out;
  }
};

std::string FrameOwner(const std::string& path) {
  if (path == "/ground") return "ground";
  return path.substr(path.rfind('/') + 1);
}

Matrix3 BodyFixedXyz(const Vector3& a) {
  return AxisRotation(Vector3::UnitX(), a.x()) * AxisRotation(Vector3::UnitY(), a.y()) *
         AxisRotation(Vector3::UnitZ(), a.z());
}

void ReadMarkers(const TiXmlElement* set, std::vector<OsimMarker>* out) {
  const TiXmlElement* objects = set ? set->FirstChildElement("objects") : nullptr;
  for (const TiXmlElement* m = objects ? objects->FirstChildElement("Marker") : nullptr; m;
       m = m->NextSiblingElement("Marker")) {
    std::string body = Text(m, "body");
    if (body.empty()) body = FrameOwner(Text(m, "socket_parent_frame"));
    out->push_back({m->Attribute("name"), body, Vec(Numbers(m, "location"))});
  }
}

/// Reads the joints of `osim` and the markers of `marker_xml` (or the model's own when empty).
OsimModel ReadOsim(const fs::path& osim, const fs::path& marker_xml = {}) {
  OsimModel model;
  TiXmlDocument doc(osim.string());
  EXPECT_TRUE(doc.LoadFile()) << osim;
  const TiXmlElement* m = doc.RootElement()->FirstChildElement("Model");
  const TiXmlElement* joints = m->FirstChildElement("JointSet")->FirstChildElement("objects");
  for (const TiXmlElement* j = joints->FirstChildElement("CustomJoint"); j;
       j = j->NextSiblingElement("CustomJoint")) {
    OsimJoint joint;
    joint.name = j->Attribute("name");
    std::map<std::string, std::pair<std::string, Transform>> frames;
    for (const TiXmlElement* f =
             j->FirstChildElement("frames")->FirstChildElement("PhysicalOffsetFrame");
         f; f = f->NextSiblingElement("PhysicalOffsetFrame"))
      frames[f->Attribute("name")] = {
          FrameOwner(Text(f, "socket_parent")),
          Transform(BodyFixedXyz(Vec(Numbers(f, "orientation"))), Vec(Numbers(f, "translation")))};
    std::tie(joint.parent, joint.parent_offset) = frames.at(Text(j, "socket_parent_frame"));
    std::tie(joint.child, joint.child_offset) = frames.at(Text(j, "socket_child_frame"));
    for (const TiXmlElement* c =
             j->FirstChildElement("coordinates")->FirstChildElement("Coordinate");
         c; c = c->NextSiblingElement("Coordinate")) {
      const std::vector<double> r = Numbers(c, "range");
      model.ranges[c->Attribute("name")] = {r.at(0), r.at(1)};
    }
    for (const TiXmlElement* a =
             j->FirstChildElement("SpatialTransform")->FirstChildElement("TransformAxis");
         a; a = a->NextSiblingElement("TransformAxis")) {
      const TiXmlElement* f = a->FirstChildElement("axis")->NextSiblingElement();
      OsimAxis axis{Text(a, "coordinates"), Vec(Numbers(a, "axis")), ParseFunction(f)};
      (std::string(a->Attribute("name")).rfind("rotation", 0) == 0 ? joint.rotations
                                                                   : joint.translations)
          .push_back(axis);
    }
    model.joints.push_back(std::move(joint));
  }
  if (marker_xml.empty()) {
    ReadMarkers(m->FirstChildElement("MarkerSet"), &model.markers);
  } else {
    TiXmlDocument markers(marker_xml.string());
    EXPECT_TRUE(markers.LoadFile()) << marker_xml;
    ReadMarkers(markers.RootElement()->FirstChildElement("MarkerSet"), &model.markers);
  }
  return model;
}

// ---- the motid model and OpenSim coordinates ----

Matrix3 Euler(const Vector3& a0, double q0, const Vector3& a1, double q1, const Vector3& a2,
              double q2) {
  return AxisRotation(a0, q0) * AxisRotation(a1, q1) * AxisRotation(a2, q2);
}

/// motid q of gait2354.urdf from OpenSim coordinate values: rotation vectors of the body-fixed
/// Z-X-Y sequences for the pelvis, hips and back, angles for the 1-DOF joints.
VectorX ToMotid(const Model& model, const std::map<std::string, double>& c) {
  VectorX q = VectorX::Zero(model.nv());
  const Vector3 x = Vector3::UnitX(), y = Vector3::UnitY(), z = Vector3::UnitZ();
  const auto set3 = [&](const std::string& joint, const Vector3& v) {
    q.segment<3>(model.link(model.FindJoint(joint)).idx_v) = v;
  };
  const int pelvis = model.FindJoint("ground_pelvis");
  q.segment<3>(model.link(pelvis).idx_v) =
      Vector3(c.at("pelvis_tx"), c.at("pelvis_ty"), c.at("pelvis_tz"));
  q.segment<3>(model.link(pelvis).idx_v + 3) =
      LogSO3(Euler(z, c.at("pelvis_tilt"), x, c.at("pelvis_list"), y, c.at("pelvis_rotation")));
  set3("hip_r", LogSO3(Euler(z, c.at("hip_flexion_r"), x, c.at("hip_adduction_r"), y,
                             c.at("hip_rotation_r"))));
  set3("hip_l", LogSO3(Euler(z, c.at("hip_flexion_l"), -x, c.at("hip_adduction_l"), -y,
                             c.at("hip_rotation_l"))));
  set3("back", LogSO3(Euler(z, c.at("lumbar_extension"), x, c.at("lumbar_bending"), y,
                            c.at("lumbar_rotation"))));
  for (const char* name : {"knee_angle_r", "ankle_angle_r", "subtalar_angle_r", "mtp_angle_r",
                           "knee_angle_l", "ankle_angle_l", "subtalar_angle_l", "mtp_angle_l"})
    q[model.link(model.FindJoint(name)).idx_v] = c.at(name);
  return q;
}

/// Model marker positions in the OpenSim ground frame (the placement frame of the root joint).
std::map<std::string, Vector3> MotidMarkers(const Model& model, const MarkerSet& markers,
                                            const VectorX& q) {
  Data data(model);
  ComputeForwardKinematics(model, q, &data);
  const Transform ground_in_world = model.link(model.FindJoint("ground_pelvis")).placement;
  std::map<std::string, Vector3> out;
  for (const Marker& m : markers.markers) {
    const Transform& X = data.pose.at(model.FindLink(m.link));
    out[m.name] = ground_in_world.Inverse().R * (X.R * m.offset + X.p - ground_in_world.p);
  }
  return out;
}

// Bodies whose pose depends on the knee translation functions, per side.
bool BelowKnee(const std::string& link, char side) {
  for (const char* b : {"tibia_", "talus_", "calcn_", "toes_"})
    if (link == std::string(b) + side) return true;
  return false;
}

const std::vector<std::string> kCoordinates = {
    "pelvis_tilt",      "pelvis_list",    "pelvis_rotation",  "pelvis_tx",
    "pelvis_ty",        "pelvis_tz",      "hip_flexion_r",    "hip_adduction_r",
    "hip_rotation_r",   "knee_angle_r",   "ankle_angle_r",    "subtalar_angle_r",
    "mtp_angle_r",      "hip_flexion_l",  "hip_adduction_l",  "hip_rotation_l",
    "knee_angle_l",     "ankle_angle_l",  "subtalar_angle_l", "mtp_angle_l",
    "lumbar_extension", "lumbar_bending", "lumbar_rotation"};

// ---- tests ----

TEST(Gait2354Model, LoadsWithOpenSimNamesJointTypesAndLimits) {
  const Model model = ReadUrdf(kUrdf);
  EXPECT_EQ(model.name(), "gait2354");
  EXPECT_EQ(model.nv(), 23);
  ASSERT_EQ(model.num_links(), 12);
  const std::map<std::string, JointType> types = {
      {"ground_pelvis", JointType::kFree},        {"hip_r", JointType::kSpherical},
      {"hip_l", JointType::kSpherical},           {"back", JointType::kSpherical},
      {"knee_angle_r", JointType::kRevolute},     {"knee_angle_l", JointType::kRevolute},
      {"ankle_angle_r", JointType::kRevolute},    {"ankle_angle_l", JointType::kRevolute},
      {"subtalar_angle_r", JointType::kRevolute}, {"subtalar_angle_l", JointType::kRevolute},
      {"mtp_angle_r", JointType::kRevolute},      {"mtp_angle_l", JointType::kRevolute}};
  for (const auto& [joint, type] : types) {
    const int i = model.FindJoint(joint);
    ASSERT_GE(i, 0) << joint;
    EXPECT_EQ(model.joint_type(i), type) << joint;
  }
  const std::map<std::string, std::string> parents = {
      {"pelvis", ""},         {"femur_r", "pelvis"},  {"tibia_r", "femur_r"},
      {"talus_r", "tibia_r"}, {"calcn_r", "talus_r"}, {"toes_r", "calcn_r"},
      {"femur_l", "pelvis"},  {"tibia_l", "femur_l"}, {"talus_l", "tibia_l"},
      {"calcn_l", "talus_l"}, {"toes_l", "calcn_l"},  {"torso", "pelvis"}};
  for (const auto& [link, parent] : parents) {
    const int i = model.FindLink(link);
    ASSERT_GE(i, 0) << link;
    EXPECT_EQ(model.parent(i), parent.empty() ? -1 : model.FindLink(parent)) << link;
  }
  // Knee range of the .osim (-120 to +10 deg); the world is z up: OpenSim's y axis maps to z.
  const JointLimits& knee = model.link(model.FindJoint("knee_angle_r")).limits;
  EXPECT_DOUBLE_EQ(knee.lower, -2.0943951);
  EXPECT_DOUBLE_EQ(knee.upper, 0.17453293);
  const Transform& ground = model.link(model.FindJoint("ground_pelvis")).placement;
  EXPECT_LT((ground.R * Vector3::UnitY() - Vector3::UnitZ()).norm(), 1e-15);
  EXPECT_EQ(model.gravity(), Vector3(0, 0, -9.81));
  // Total mass of the generic model, 75.16 kg (sum of the .osim body masses).
  double mass = 0.0;
  for (const Link& l : model.links()) mass += l.inertia.mass();
  EXPECT_NEAR(mass, 11.777 + 2 * (9.3014 + 3.7075 + 0.1 + 1.25 + 0.2166) + 34.2366, 1e-12);
}

TEST(Gait2354Model, MarkerSetHasTheOpenSimMarkersOnModelLinks) {
  const Model model = ReadUrdf(kUrdf);
  const MarkerSet markers = ReadMarkerSet(kMarkers);
  EXPECT_EQ(markers.size(), 39);
  for (const Marker& m : markers.markers) EXPECT_GE(model.FindLink(m.link), 0) << m.name;
  const std::map<std::string, std::string> on = {{"R.ASIS", "pelvis"},
                                                 {"Sternum", "torso"},
                                                 {"L.Knee.Lat", "femur_l"},
                                                 {"R.Shank.Rear", "tibia_r"},
                                                 {"R.Toe.Tip", "calcn_r"}};
  for (const auto& [name, link] : on) {
    ASSERT_GE(markers.Find(name), 0) << name;
    EXPECT_EQ(markers.markers[markers.Find(name)].link, link) << name;
  }
}

// A calibrated skeleton goes back to URDF: writing and reading the model keeps its kinematics.
TEST(Gait2354Model, WritesBackToUrdfWithTheSameKinematics) {
  const Model model = ReadUrdf(kUrdf);
  const Model back = ParseUrdf(UrdfString(model), "written.urdf");
  ASSERT_EQ(back.nv(), model.nv());
  ASSERT_EQ(back.num_links(), model.num_links());
  Data a(model), b(back);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    VectorX q(model.nv());
    for (int v = 0; v < model.nv(); ++v) q[v] = angle(rng);
    ComputeForwardKinematics(model, q, &a);
    ComputeForwardKinematics(back, q, &b);
    for (int i = 0; i < model.num_links(); ++i) {
      EXPECT_EQ(back.link(i).name, model.link(i).name);
      EXPECT_LT((a.pose[i].p - b.pose[i].p).norm(), 1e-12) << model.link(i).name;
      EXPECT_LT((a.pose[i].R - b.pose[i].R).norm(), 1e-12) << model.link(i).name;
    }
  }
}

// The reference kinematics reproduces OpenSim's own marker positions of the scaled subject01
// model at the marker placer's static pose. Tolerance 2 um: both files store rounded numbers
// (marker locations with 6 significant digits, the .mot with 8 decimals).
TEST(Gait2354Model, ReferenceKinematicsReproducesOpenSimStaticPose) {
  MOTID_SHARED_FILE_OR_SKIP(osim, std::string(kSubject01) + "/reference/subject01_simbody.osim");
  MOTID_SHARED_FILE_OR_SKIP(mot,
                            std::string(kSubject01) + "/reference/subject01_static_output.mot");
  const OsimModel model = ReadOsim(osim);
  ASSERT_EQ(model.markers.size(), 39u);
  std::ifstream in(mot);
  std::string line;
  while (std::getline(in, line) && line.rfind("endheader", 0) != 0) {
  }
  std::getline(in, line);
  std::vector<std::string> labels;
  std::istringstream head(line);
  for (std::string l; std::getline(head, l, '\t');) labels.push_back(l);
  std::map<std::string, double> row;
  for (std::size_t k = 0; k < labels.size(); ++k) in >> row[labels[k]];
  ASSERT_TRUE(in) << mot;
  std::map<std::string, double> q;
  for (const std::string& c : kCoordinates) q[c] = row.at(c);  // radians (inDegrees=no)
  EXPECT_GT(std::abs(q.at("knee_angle_l")), 0.02);             // the knee splines are exercised
  for (const auto& [name, p] : model.MarkerPositions(q)) {
    const Vector3 stored(row.at(name + "_tx"), row.at(name + "_ty"), row.at(name + "_tz"));
    EXPECT_LT((p - stored).norm(), 2e-6) << name;
  }
}

// In the default pose (all coordinates 0) the knee hinge sits exactly where the OpenSim knee puts
// the tibia at 0 deg, so every marker agrees with the generic model up to rounding (1e-9 m).
TEST(Gait2354Model, DefaultPoseMarkersMatchTheGenericModel) {
  MOTID_SHARED_FILE_OR_SKIP(osim, std::string(kSubject01) + "/gait2354_simbody.osim");
  MOTID_SHARED_FILE_OR_SKIP(xml, std::string(kSubject01) + "/gait2354_Scale_MarkerSet.xml");
  const OsimModel reference = ReadOsim(osim, xml);
  const Model model = ReadUrdf(kUrdf);
  const MarkerSet markers = ReadMarkerSet(kMarkers);
  const std::map<std::string, Vector3> expected = reference.MarkerPositions({});
  const std::map<std::string, Vector3> actual =
      MotidMarkers(model, markers, VectorX::Zero(model.nv()));
  ASSERT_EQ(expected.size(), 39u);
  ASSERT_EQ(actual.size(), 39u);
  for (const auto& [name, p] : expected) {
    ASSERT_TRUE(actual.count(name)) << name;
    EXPECT_LT((actual.at(name) - p).norm(), 1e-9) << name;
  }
  // A sanity anchor independent of both: R.ASIS of the generic model sits at its pelvis offset.
  EXPECT_LT((actual.at("R.ASIS") - Vector3(0.02, 0.03, 0.128)).norm(), 1e-12);
}

// Random poses over walking ranges: markers above the knees agree to rounding (the Euler
// sequences map exactly onto spherical rotation vectors); markers below a knee are displaced by
// exactly the knee translation the fixed hinge leaves out, |t(theta) - t(0)|, which the splines
// bound by 15.2 mm over -70 to +5 deg.
TEST(Gait2354Model, RandomPosesMatchOpenSimUpToTheKneeHinge) {
  MOTID_SHARED_FILE_OR_SKIP(osim, std::string(kSubject01) + "/gait2354_simbody.osim");
  MOTID_SHARED_FILE_OR_SKIP(xml, std::string(kSubject01) + "/gait2354_Scale_MarkerSet.xml");
  const OsimModel reference = ReadOsim(osim, xml);
  const Model model = ReadUrdf(kUrdf);
  const MarkerSet markers = ReadMarkerSet(kMarkers);
  const auto knee_translation = [&](char side, double angle) {
    Vector3 t = Vector3::Zero();
    for (const OsimJoint& j : reference.joints)
      if (j.name == std::string("knee_") + side)
        for (const OsimAxis& a : j.translations) t += a.axis.normalized() * a.f(angle);
    return t;
  };
  double worst_gap = 0.0;  // largest knee translation left out over the sampled angles
  std::mt19937 rng(2354);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::map<std::string, double> c;
    for (const std::string& name : kCoordinates) {
      const auto [lo, hi] = reference.ranges.at(name);
      // Walking-like ranges: half the angular ranges, knees -70 to +5 deg, a pelvis in the room.
      double a = 0.5 * lo, b = 0.5 * hi;
      if (name.rfind("knee", 0) == 0) a = -70 * kDeg, b = 5 * kDeg;
      if (name == "pelvis_tx" || name == "pelvis_tz") a = -1.0, b = 1.0;
      if (name == "pelvis_ty") a = 0.8, b = 1.1;
      c[name] = a + (b - a) * unit(rng);
    }
    const std::map<std::string, Vector3> expected = reference.MarkerPositions(c);
    const std::map<std::string, Vector3> actual = MotidMarkers(model, markers, ToMotid(model, c));
    for (const Marker& m : markers.markers) {
      const double error = (actual.at(m.name) - expected.at(m.name)).norm();
      double gap = 0.0;
      for (char side : {'r', 'l'})
        if (BelowKnee(m.link, side))
          gap = (knee_translation(side, c.at(std::string("knee_angle_") + side)) -
                 knee_translation(side, 0.0))
                    .norm();
      worst_gap = std::max(worst_gap, gap);
      EXPECT_NEAR(error, gap, 1e-9) << m.name << " trial " << trial;
    }
  }
  EXPECT_GT(worst_gap, 1e-3);  // the comparison saw the approximation
  EXPECT_LT(worst_gap, 0.0153);
}

}  // namespace
}  // namespace motid
