// The .osim reader: OpenSim's own marker positions for the subject01 static pose, the three
// shared model files (versions 40000, 20302, 10901), each joint type against its definition, the
// function types, coupler elimination, prescribed coordinates and the error messages.
// Tests that need ../shared skip with a message when it is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <unistd.h>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/io/opensim_table.h"
#include "motid/model/builders.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/model_file.h"
#include "motid/model/osim.h"
#include "motid/spatial/so3.h"
#include "motid/testing/random_state.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

namespace fs = std::filesystem;

constexpr char kSubject01[] = "data/mocap/opensim-gait2354-subject01/";

// The first row of a .mot/.sto table: column name -> value.
std::map<std::string, double> ReadOneRow(const fs::path& path) {
  const TimeTable t = ReadOpenSimTable(path);
  std::map<std::string, double> row;
  for (int c = 0; c < t.num_columns(); ++c) row[t.labels[c]] = t.values(0, c);
  return row;
}

TEST(Osim, MarkersMatchOpenSimStaticPose) {
  MOTID_SHARED_FILE_OR_SKIP(osim, std::string(kSubject01) + "reference/subject01_simbody.osim");
  MOTID_SHARED_FILE_OR_SKIP(mot, std::string(kSubject01) + "reference/subject01_static_output.mot");
  const OsimModel m = ReadOsim(osim);
  EXPECT_EQ(m.version, 40000);
  EXPECT_EQ(m.model.nv(), 23);
  EXPECT_EQ(m.markers.size(), 39u);
  const std::map<std::string, double> row = ReadOneRow(mot);  // inDegrees=no
  VectorX q = DefaultCoordinates(m);
  for (const OsimCoordinate& c : m.coordinates) {
    ASSERT_TRUE(row.count(c.name)) << c.name;
    q[c.index] = row.at(c.name);
  }
  Data d(m.model);
  ComputeForwardKinematics(m.model, q, &d);
  double worst = 0.0;
  int compared = 0;
  for (const OsimMarker& mk : m.markers) {
    if (!row.count(mk.name + "_tx")) continue;
    const Transform& A = d.pose[m.model.FindLink(mk.link)];
    const Vector3 x = A.R * mk.location + A.p;
    const Vector3 ref(row.at(mk.name + "_tx"), row.at(mk.name + "_ty"), row.at(mk.name + "_tz"));
    worst = std::max(worst, (x - ref).cwiseAbs().maxCoeff());
    EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 5e-6) << mk.name;
    ++compared;
  }
  EXPECT_EQ(compared, 39);
  std::cout << "subject01 static pose: " << compared << " markers, worst coordinate error " << worst
            << " m\n";
}

TEST(Osim, ReadsTheSharedModelsOfEveryVersion) {
  struct Case {
    std::string file;
    int version;
    int nv;
    std::string coordinate;
  };
  const std::vector<Case> cases = {
      {std::string(kSubject01) + "gait2354_simbody.osim", 40000, 23, "knee_angle_r"},
      {"data/mocap/opensim-core-id-tests/subject01.osim", 20302, 23, "knee_angle_r"},
      {"data/mocap/opensim-core-id-tests/arm26.osim", 10901, 2, "r_elbow_flex"}};
  int found = 0;
  for (const Case& c : cases) {
    const std::optional<fs::path> p = testing::SharedFile(c.file);
    if (!p) continue;
    ++found;
    const OsimModel m = ReadOsim(*p);
    EXPECT_EQ(m.version, c.version) << c.file;
    EXPECT_EQ(m.model.nv(), c.nv) << c.file;
    bool has = false;
    for (const OsimCoordinate& oc : m.coordinates) has = has || oc.name == c.coordinate;
    EXPECT_TRUE(has) << c.file << " " << c.coordinate;
    EXPECT_FALSE(m.ignored.empty()) << c.file << ": muscles are reported as ignored";
    // The model names its coordinates as OpenSim does, in q order.
    const std::vector<std::string> names = CoordinateNames(m.model);
    ASSERT_EQ(names.size(), m.coordinates.size()) << c.file;
    for (const OsimCoordinate& oc : m.coordinates) EXPECT_EQ(names[oc.index], oc.name) << c.file;
  }
  if (found == 0) GTEST_SKIP() << "no shared .osim file found (set MOTID_SHARED)";
}

// A minimal OpenSim 4 document with one joint of the given XML between ground and a body.
std::string Document(const std::string& joint, const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><Model name="t">
<gravity>0 -9.8 0</gravity>
<BodySet><objects>
<Body name="b"><mass>2</mass><mass_center>0.1 0.2 0.3</mass_center>
<inertia>0.1 0.2 0.3 0.01 0.02 0.03</inertia></Body>
</objects></BodySet>
<JointSet><objects>)" +
         joint + R"(</objects></JointSet>)" + extra + R"(
<MarkerSet><objects><Marker name="m"><socket_parent_frame>/bodyset/b</socket_parent_frame>
<location>0.3 -0.2 0.1</location></Marker></objects></MarkerSet>
</Model></OpenSimDocument>)";
}

std::string Frames() {
  return R"(<socket_parent_frame>ground_offset</socket_parent_frame>
<socket_child_frame>b_offset</socket_child_frame>
<frames>
<PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent>
<translation>0.1 0.9 -0.2</translation><orientation>0.3 -0.2 0.5</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="b_offset"><socket_parent>/bodyset/b</socket_parent>
<translation>0.05 -0.1 0.02</translation><orientation>-0.1 0.4 0.2</orientation></PhysicalOffsetFrame>
</frames>)";
}

std::string Coordinate(const std::string& name, const std::string& more = "") {
  return "<Coordinate name=\"" + name + "\"><default_value>0.2</default_value>" + more +
         "</Coordinate>";
}

Matrix3 Xyz(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Vector3::UnitX()) * Eigen::AngleAxisd(b, Vector3::UnitY()) *
          Eigen::AngleAxisd(c, Vector3::UnitZ()))
      .toRotationMatrix();
}

// World pose of the body frame B (not the link frame) for coordinates q.
Transform BodyPose(const OsimModel& m, const VectorX& q) {
  Data d(m.model);
  ComputeForwardKinematics(m.model, q, &d);
  const Transform C(Xyz(-0.1, 0.4, 0.2), Vector3(0.05, -0.1, 0.02));  // b_offset in B
  return d.pose[0] * C.Inverse();
}

// Each standard joint against OpenSim's definition, written out by hand.
TEST(Osim, StandardJointsFollowOpenSimDefinitions) {
  const Transform P(Xyz(0.3, -0.2, 0.5), Vector3(0.1, 0.9, -0.2));
  const Transform Cinv = Transform(Xyz(-0.1, 0.4, 0.2), Vector3(0.05, -0.1, 0.02)).Inverse();
  struct Case {
    std::string type;
    int n;
    std::function<Transform(const VectorX&)> motion;
  };
  const auto R = [](const Vector3& a, double t) {
    return Matrix3(Eigen::AngleAxisd(t, a).toRotationMatrix());
  };
  const Vector3 X = Vector3::UnitX(), Y = Vector3::UnitY(), Z = Vector3::UnitZ();
  const std::vector<Case> cases = {
      {"PinJoint", 1, [&](const VectorX& q) { return Transform(R(Z, q[0]), Vector3::Zero()); }},
      {"SliderJoint", 1,
       [&](const VectorX& q) { return Transform(Matrix3::Identity(), q[0] * X); }},
      {"WeldJoint", 0, [&](const VectorX&) { return Transform(); }},
      {"UniversalJoint", 2,
       [&](const VectorX& q) { return Transform(R(X, q[0]) * R(Y, q[1]), Vector3::Zero()); }},
      {"BallJoint", 3,
       [&](const VectorX& q) {
         return Transform(R(X, q[0]) * R(Y, q[1]) * R(Z, q[2]), Vector3::Zero());
       }},
      {"FreeJoint", 6, [&](const VectorX& q) {
         return Transform(R(X, q[0]) * R(Y, q[1]) * R(Z, q[2]), q.tail<3>());
       }}};
  for (const Case& c : cases) {
    std::string coords;
    for (int k = 0; k < c.n; ++k) {
      std::string name = "c";
      name += std::to_string(k);
      coords += Coordinate(name);
    }
    std::ostringstream joint;  // (a stream: GCC 12 warns falsely on chained + of short strings)
    joint << '<' << c.type << " name=\"j\">" << Frames() << "<coordinates>" << coords
          << "</coordinates></" << c.type << '>';
    const std::string xml = Document(joint.str());
    const OsimModel m = ParseOsim(xml, "test.osim");
    ASSERT_EQ(m.model.nv(), c.n) << c.type;
    VectorX q(c.n);
    for (int k = 0; k < c.n; ++k) q[k] = 0.3 * (k + 1) - 0.7;
    const Transform expect = P * c.motion(q) * Cinv;
    const Transform got = BodyPose(m, q);
    EXPECT_LT((got.Matrix() - expect.Matrix()).norm(), 1e-12) << c.type;
    EXPECT_EQ(m.coordinates.size(), static_cast<std::size_t>(c.n));
    // The marker and the inertia live in the link (child offset) frame.
    ASSERT_EQ(m.markers.size(), 1u);
    Data d(m.model);
    ComputeForwardKinematics(m.model, q, &d);
    const Vector3 x = d.pose[0].R * m.markers[0].location + d.pose[0].p;
    EXPECT_LT((x - (got.R * Vector3(0.3, -0.2, 0.1) + got.p)).norm(), 1e-12) << c.type;
    EXPECT_NEAR(m.model.link(0).inertia.mass(), 2.0, 0.0);
  }
}

// A CustomJoint with every function type, a prescribed coordinate and a coupler constraint.
TEST(Osim, CustomJointFunctionsCouplersAndPrescribedCoordinates) {
  const std::string joint = R"(<CustomJoint name="j">)" + Frames() + "<coordinates>" +
                            Coordinate("a", "<range>-1 1</range><clamped>true</clamped>") +
                            Coordinate("b", "<locked>true</locked>") +
                            Coordinate("p", "<prescribed>true</prescribed>") + Coordinate("d") +
                            R"(</coordinates><SpatialTransform>
<TransformAxis name="rotation1"><coordinates>a</coordinates><axis>0 0 1</axis>
  <LinearFunction name="function"><coefficients>2 0.1</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="rotation2"><coordinates>b</coordinates><axis>1 0 0</axis>
  <PolynomialFunction name="function"><coefficients>0.5 -1 0.2</coefficients></PolynomialFunction></TransformAxis>
<TransformAxis name="rotation3"><coordinates>p</coordinates><axis>0 1 0</axis>
  <LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="translation1"><coordinates>a</coordinates><axis>1 0 0</axis>
  <MultiplierFunction name="function"><function><SimmSpline><x>-2 -1 0 1 2</x><y>0 0.1 0.3 0.2 0.0</y></SimmSpline></function><scale>1.5</scale></MultiplierFunction></TransformAxis>
<TransformAxis name="translation2"><coordinates>d</coordinates><axis>0 1 0</axis>
  <NaturalCubicSpline name="function"><x>-2 -0.5 1 2</x><y>0.1 -0.1 0.05 0.2</y></NaturalCubicSpline></TransformAxis>
<TransformAxis name="translation3"><coordinates></coordinates><axis>0 0 1</axis>
  <Constant name="function"><value>0.07</value></Constant></TransformAxis>
</SpatialTransform></CustomJoint>)";
  const std::string coupler = R"(<ConstraintSet><objects><CoordinateCouplerConstraint name="cc">
<independent_coordinate_names>a</independent_coordinate_names>
<dependent_coordinate_name>d</dependent_coordinate_name>
<coupled_coordinates_function><LinearFunction><coefficients>-0.5 0.3</coefficients></LinearFunction></coupled_coordinates_function>
</CoordinateCouplerConstraint></objects></ConstraintSet>)";
  const OsimModel m = ParseOsim(Document(joint, coupler), "test.osim");
  // p prescribed (a constant at its default 0.2), d = -0.5 a + 0.3 eliminated: q = [a, b].
  ASSERT_EQ(m.model.nv(), 2);
  ASSERT_EQ(m.coordinates.size(), 2u);
  EXPECT_EQ(m.coordinates[0].name, "a");
  EXPECT_TRUE(m.coordinates[0].clamped);
  EXPECT_EQ(m.coordinates[0].range_max, 1.0);
  EXPECT_TRUE(m.coordinates[1].locked);
  const double a = 0.4, b = -0.3;
  const CoupledFunction simm = SimmSpline({-2, -1, 0, 1, 2}, {0, 0.1, 0.3, 0.2, 0.0});
  const CoupledFunction natural = NaturalCubicSpline({-2, -0.5, 1, 2}, {0.1, -0.1, 0.05, 0.2});
  const auto R = [](const Vector3& ax, double t) {
    return Matrix3(Eigen::AngleAxisd(t, ax).toRotationMatrix());
  };
  const Matrix3 RJ = R(Vector3::UnitZ(), 2 * a + 0.1) * R(Vector3::UnitX(), 0.5 * b * b - b + 0.2) *
                     R(Vector3::UnitY(), 0.2);
  const Vector3 pJ(1.5 * simm(a), natural(-0.5 * a + 0.3), 0.07);
  const Transform P(Xyz(0.3, -0.2, 0.5), Vector3(0.1, 0.9, -0.2));
  const Transform Cinv = Transform(Xyz(-0.1, 0.4, 0.2), Vector3(0.05, -0.1, 0.02)).Inverse();
  const Transform expect = P * Transform(RJ, pJ) * Cinv;
  VectorX q(2);
  q << a, b;
  EXPECT_LT((BodyPose(m, q).Matrix() - expect.Matrix()).norm(), 1e-12);
}

TEST(Osim, SplinesInterpolateAndMatchTheirDerivatives) {
  const std::vector<double> x = {-2.0944,   -1.22173, -0.523599, -0.349066,
                                 -0.174533, 0.159149, 2.0944};
  const std::vector<double> y = {-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396};
  for (const CoupledFunction& f : {SimmSpline(x, y), NaturalCubicSpline(x, y)}) {
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(f(x[k]), y[k], 1e-15);
    for (double t : {-3.0, -1.0, -0.2, 0.0, 1.0, 2.5}) {
      double v, d1, d2;
      f.Evaluate(t, &v, &d1, &d2);
      const double h = 1e-6;
      EXPECT_NEAR(d1, (f(t + h) - f(t - h)) / (2 * h), 1e-7) << t;
      double vp, d1p, d2p, vm, d1m, d2m;
      f.Evaluate(t + h, &vp, &d1p, &d2p);
      f.Evaluate(t - h, &vm, &d1m, &d2m);
      EXPECT_NEAR(d2, (d1p - d1m) / (2 * h), 1e-6) << t;
    }
  }
  // Natural: zero curvature at the end knots (from inside).
  const CoupledFunction n = NaturalCubicSpline(x, y);
  double v, d1, d2;
  n.Evaluate(x.front() + 1e-12, &v, &d1, &d2);
  EXPECT_NEAR(d2, 0.0, 1e-9);
  n.Evaluate(x.back() - 1e-12, &v, &d1, &d2);
  EXPECT_NEAR(d2, 0.0, 1e-9);
  // SimmSpline with four or more points reproduces a cubic exactly (third derivatives from
  // divided differences).
  std::vector<double> cx = {-1.0, -0.3, 0.4, 1.2, 2.0}, cy;
  for (double t : cx) cy.push_back(0.3 * t * t * t - t * t + 0.5 * t - 0.2);
  const CoupledFunction c = SimmSpline(cx, cy);
  for (double t : {-0.8, 0.0, 0.9, 1.7})
    EXPECT_NEAR(c(t), 0.3 * t * t * t - t * t + 0.5 * t - 0.2, 1e-12);
}

void ExpectError(const std::string& xml, const std::string& part) {
  try {
    ParseOsim(xml, "bad.osim");
    ADD_FAILURE() << "no error, expected '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Osim, ErrorsNameFileLineAndElement) {
  ExpectError(Document("<PlanarJoint name=\"pj\">" + Frames() + "</PlanarJoint>"),
              "bad.osim:8: <PlanarJoint> 'pj': unsupported joint type 'PlanarJoint'");
  ExpectError(Document(R"(<CustomJoint name="j">)" + Frames() + "<coordinates>" + Coordinate("a") +
                       R"(</coordinates><SpatialTransform>
<TransformAxis name="rotation1"><coordinates>a</coordinates><axis>0 0 1</axis>
<StepFunction name="function"></StepFunction></TransformAxis></SpatialTransform></CustomJoint>)"),
              "<StepFunction> 'function': unsupported function type 'StepFunction'");
  ExpectError(Document("<PinJoint name=\"j\">" + Frames() + "</PinJoint>"),
              "a PinJoint needs 1 coordinates, found 0");
  ExpectError("<OpenSimDocument Version=\"40000\"><Model>", "bad.osim:");
  ExpectError("<robot/>", "not an OpenSim document");
  ExpectError(Document(R"(<PinJoint name="j"><socket_parent_frame>/ground</socket_parent_frame>
<socket_child_frame>/bodyset/nobody</socket_child_frame><coordinates>)" +
                       Coordinate("a") + "</coordinates></PinJoint>"),
              "frame '/bodyset/nobody' is neither a body nor one of its frames");
  // TinyXML reads a UTF-8 sequence by its lead byte and ran past the end of a broken one.
  ExpectError(
      "<?xml v\xaf"
      "ersion?><OpenSimDocument/>",
      "bad.osim: not UTF-8 text (byte 7); an .osim file is XML text in UTF-8");
  ExpectError(std::string("<OpenSimDocument>\0</OpenSimDocument>", 36),
              "bad.osim: not a text file (byte 17 is 0x00)");
}

// A coordinate that drives no axis of its CustomJoint is an error, not an index of -1 into the
// axis list (the simplification to a revolute or prismatic joint did that first).
TEST(Osim, ACoordinateThatDrivesNoAxisIsAnError) {
  ExpectError(Document(R"(<CustomJoint name="j">)" + Frames() + "<coordinates>" + Coordinate("a") +
                       R"(</coordinates><SpatialTransform>
<TransformAxis name="rotation1"><axis>0 0 1</axis></TransformAxis></SpatialTransform></CustomJoint>)"),
              "coordinate 0 drives no axis");
  ExpectError(Document("<PinJoint name=\"j\">" + Frames() + "<coordinates>" + Coordinate("a b") +
                       "</coordinates></PinJoint>"),
              "coordinate name 'a b' is empty or holds a blank");
}

// Written as OpenSim 4 and read back: same coordinates (names, defaults, flags), same marker
// positions and the same inverse dynamics at random states.
void ExpectSameModel(const OsimModel& a, const OsimModel& b, const std::string& what) {
  ASSERT_EQ(a.model.nv(), b.model.nv()) << what;
  ASSERT_EQ(a.model.num_links(), b.model.num_links()) << what;
  ASSERT_EQ(a.coordinates.size(), b.coordinates.size()) << what;
  for (std::size_t c = 0; c < a.coordinates.size(); ++c) {
    EXPECT_EQ(a.coordinates[c].name, b.coordinates[c].name) << what;
    EXPECT_EQ(a.coordinates[c].default_value, b.coordinates[c].default_value) << what;
    EXPECT_EQ(a.coordinates[c].range_min, b.coordinates[c].range_min) << what;
    EXPECT_EQ(a.coordinates[c].locked, b.coordinates[c].locked) << what;
    EXPECT_EQ(a.coordinates[c].clamped, b.coordinates[c].clamped) << what;
  }
  for (int i = 0; i < a.model.num_links(); ++i)
    EXPECT_EQ(a.model.joint_type(i), b.model.joint_type(i)) << what << " link " << i;
  ASSERT_EQ(a.markers.size(), b.markers.size()) << what;
  Data da(a.model), db(b.model);
  for (int seed = 1; seed <= 3; ++seed) {
    const testing::State s = testing::RandomState(a.model, seed);
    const VectorX ta = ComputeInverseDynamics(a.model, s.q, s.qd, s.qdd, &da);
    const VectorX tb = ComputeInverseDynamics(b.model, s.q, s.qd, s.qdd, &db);
    EXPECT_LE((ta - tb).lpNorm<Eigen::Infinity>(), 1e-9 * std::max(1.0, ta.norm())) << what;
    ComputeForwardKinematics(a.model, s.q, &da);
    ComputeForwardKinematics(b.model, s.q, &db);
    for (std::size_t k = 0; k < a.markers.size(); ++k) {
      const OsimMarker &ma = a.markers[k], &mb = b.markers[k];
      EXPECT_EQ(ma.name, mb.name);
      const Transform& Aa = da.pose[a.model.FindLink(ma.link)];
      const Transform& Ab = db.pose[b.model.FindLink(mb.link)];
      EXPECT_LT((Aa.R * ma.location + Aa.p - Ab.R * mb.location - Ab.p).norm(), 1e-12) << what;
    }
  }
}

TEST(Osim, WriterRoundTripKeepsKinematicsAndDynamics) {
  std::vector<std::pair<std::string, OsimModel>> models;
  for (const char* type : {"PinJoint", "SliderJoint", "WeldJoint", "UniversalJoint"}) {
    const int n = std::string(type) == "PinJoint" || std::string(type) == "SliderJoint" ? 1
                  : std::string(type) == "WeldJoint"                                    ? 0
                                                                                        : 2;
    std::string coords;
    for (int k = 0; k < n; ++k) {
      std::string name = "q";
      name += std::to_string(k);
      coords += Coordinate(name, "<range>-0.5 2</range><locked>true</locked>");
    }
    std::ostringstream joint;
    joint << '<' << type << " name=\"j\">" << Frames() << "<coordinates>" << coords
          << "</coordinates></" << type << '>';
    models.emplace_back(type, ParseOsim(Document(joint.str()), "t.osim"));
  }
  if (const std::optional<fs::path> p =
          testing::SharedFile(std::string(kSubject01) + "reference/subject01_simbody.osim"))
    models.emplace_back("subject01", ReadOsim(*p));
  if (const std::optional<fs::path> p =
          testing::SharedFile("data/mocap/opensim-core-id-tests/arm26.osim"))
    models.emplace_back("arm26", ReadOsim(*p));
  for (const auto& [name, m] : models) {
    const std::string text = OsimString(m);
    const OsimModel back = ParseOsim(text, name + ".osim");
    EXPECT_EQ(back.version, 40000);
    ExpectSameModel(m, back, name);
  }
}

TEST(Osim, WriterRefusesWhatOpenSimCannotHold) {
  ModelBuilder b("ball");
  b.AddLink("a", -1, SphericalJoint{}, Transform(), SpatialInertia());
  OsimModel m;
  m.model = b.Finalize();
  try {
    OsimString(m);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'a_joint'"), std::string::npos) << e.what();
  }
}

TEST(LoadModel, DispatchesOnTheExtensionCaseInsensitively) {
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("motid_load_model_").append(std::to_string(::getpid())));
  fs::create_directories(dir);
  const OsimModel m = ParseOsim(Document("<PinJoint name=\"j\">" + Frames() + "<coordinates>" +
                                         Coordinate("knee") + "</coordinates></PinJoint>"),
                                "t.osim");
  WriteOsim(m, dir / "Model.OSIM");
  const LoadedModel l = LoadModel(dir / "Model.OSIM");
  EXPECT_EQ(l.format, "osim");
  ASSERT_EQ(l.coordinates.size(), 1u);
  EXPECT_EQ(l.coordinates[0].name, "knee");
  EXPECT_EQ(l.markers.size(), 1u);
  const LoadedModel u = LoadModel(fs::path(MOTID_DATA_DIR) / "models" / "gait2354.urdf");
  EXPECT_EQ(u.format, "urdf");
  EXPECT_EQ(static_cast<int>(u.coordinates.size()), u.model.nv());
  try {
    LoadModel(dir / "model.xyz");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown model format '.xyz'"), std::string::npos);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace motid
