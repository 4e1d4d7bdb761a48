#include "motid/io/force_plates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "motid/io/opensim_table.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

using testing::ThrowsErrorWith;

Matrix3 RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// A wrench applied to a plate: force F (plate axes) at the surface point (px, py, 0) from the
// centre, with free moment T about the normal.
struct TrueLoad {
  Vector3 force;  // plate axes [N]
  double px, py;  // [m]
  double free;    // [N m]
  Vector3 MomentAboutCentre() const {
    return Vector3(px, py, 0.0).cross(force) + Vector3(0.0, 0.0, free);
  }
};

// One plate of the given type whose corners lie in the plane z = 0 of a frame rotated by R and
// centred at c, with `samples` random loads; channels in N, mm and N mm.
struct SyntheticPlate {
  C3dData c3d;
  Matrix3 R;
  Vector3 c;
  std::vector<TrueLoad> loads;
};

SyntheticPlate MakePlate(int type, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SyntheticPlate s;
  s.R = RandomRotation(rng);
  s.c = Vector3(u(rng), u(rng), u(rng));
  const double hx = 0.25, hy = 0.3;  // half sizes [m]
  const Eigen::Vector2d quad[4] = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
  ForcePlatform fp;
  fp.type = type;
  for (int k = 0; k < 4; ++k)
    fp.corners.col(k) = s.c + s.R * Vector3(quad[k].x(), quad[k].y(), 0.0);
  fp.origin = type == 3 ? Vector3(0.21, 0.17, -0.04) : Vector3(0.002, -0.001, 0.04);
  const int channels = type == 3 ? 8 : 6;
  for (int k = 0; k < channels; ++k) fp.channels.push_back(k);
  Matrix6 cal = Matrix6::Identity();
  if (type == 4) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) cal(i, j) = (i == j ? 1.0 : 0.05 * u(rng)) * (j < 3 ? 2.0 : 700);
    fp.calibration = cal;
  }
  C3dAnalog& a = s.c3d.analog;
  a.rate = 1000.0;
  a.samples_per_frame = 4;
  const char* units2[] = {"N", "N", "N", "Nmm", "Nmm", "Nmm", "N", "N"};
  const char* units1[] = {"N", "N", "N", "mm", "mm", "Nmm"};
  for (int k = 0; k < channels; ++k) {
    a.labels.push_back("c" + std::to_string(k + 1));
    a.units.push_back(type == 4 ? "V" : type == 1 ? units1[k] : type == 3 ? "N" : units2[k]);
  }
  a.values.resize(samples, channels);
  for (int i = 0; i < samples; ++i) {
    TrueLoad L{Vector3(80 * u(rng), 80 * u(rng), 400 + 300 * u(rng)), 0.2 * u(rng), 0.25 * u(rng),
               3 * u(rng)};
    s.loads.push_back(L);
    const Vector3 F = L.force, Mc = L.MomentAboutCentre();
    Eigen::VectorXd row(channels);
    if (type == 1) {
      row << F, 1000 * L.px, 1000 * L.py, 1000 * L.free;
    } else if (type == 3) {
      const double A = fp.origin.x(), B = fp.origin.y();
      const Vector3 Ms = Mc - Vector3(0, 0, std::abs(fp.origin.z())).cross(F);
      Eigen::Matrix<double, 6, 8> map = Eigen::Matrix<double, 6, 8>::Zero();
      map.row(0) << 1, 1, 0, 0, 0, 0, 0, 0;
      map.row(1) << 0, 0, 1, 1, 0, 0, 0, 0;
      map.row(2) << 0, 0, 0, 0, 1, 1, 1, 1;
      map.row(3) << 0, 0, 0, 0, B, B, -B, -B;
      map.row(4) << 0, 0, 0, 0, -A, A, A, -A;
      map.row(5) << -B, B, A, -A, 0, 0, 0, 0;
      Vector6 w;
      w << F, Ms;
      row = map.completeOrthogonalDecomposition().solve(w);
    } else {
      const Vector3 Mo = Mc - fp.origin.cross(F);
      Vector6 w;
      w << F, 1000 * Mo;
      row = type == 4 ? Vector6(cal.lu().solve(w)) : w;
    }
    a.values.row(i) = row.transpose();
  }
  s.c3d.force_platforms.push_back(fp);
  return s;
}

class ForcePlateTypes : public ::testing::TestWithParam<int> {};

TEST_P(ForcePlateTypes, RecoversAKnownWrench) {
  const int type = GetParam();
  const SyntheticPlate s = MakePlate(type, 12, 7u + static_cast<unsigned>(type));
  const ForcePlateData d = ComputeForcePlates(s.c3d, "synthetic.c3d");
  ASSERT_EQ(d.plates.size(), 1u);
  ASSERT_EQ(d.time.size(), 12);
  EXPECT_DOUBLE_EQ(d.time[5], 0.005);
  const ForcePlateSignals& p = d.plates[0];
  EXPECT_LT((p.centre - s.c).norm(), 1e-12);
  EXPECT_LT((p.rotation - s.R).norm(), 1e-12);
  for (int i = 0; i < 12; ++i) {
    const TrueLoad& L = s.loads[static_cast<std::size_t>(i)];
    const Vector3 f = s.R * L.force, cop = s.c + s.R * Vector3(L.px, L.py, 0.0);
    const Vector3 free = s.R.col(2) * L.free, m = s.R * L.MomentAboutCentre();
    EXPECT_LT((p.force.row(i).transpose() - f).norm(), 1e-9 * f.norm()) << i;
    EXPECT_LT((p.cop.row(i).transpose() - cop).norm(), 1e-10) << i;
    EXPECT_LT((p.free_moment.row(i).transpose() - free).norm(), 1e-9) << i;
    EXPECT_LT((p.moment.row(i).transpose() - m).norm(), 1e-9 * m.norm()) << i;
    // The wrench about the centre equals the force at the COP plus the free moment.
    const Vector3 back = (p.cop.row(i) - p.centre.transpose()).transpose().cross(f) + free;
    EXPECT_LT((back - m).norm(), 1e-9 * m.norm()) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Types, ForcePlateTypes, ::testing::Values(1, 2, 3, 4));

TEST(ForcePlates, PointRateAndThreshold) {
  SyntheticPlate s = MakePlate(2, 12, 3u);
  s.c3d.analog.values.row(4).setZero();  // first sample of the second frame: no load
  ForcePlateOptions o;
  o.rate = ForcePlateRate::kPoint;
  ForcePlateData d = ComputeForcePlates(s.c3d, "t.c3d", o);
  ASSERT_EQ(d.time.size(), 3);
  EXPECT_DOUBLE_EQ(d.time[1], 0.004);
  EXPECT_TRUE(std::isnan(d.plates[0].cop(1, 0)));
  EXPECT_FALSE(std::isnan(d.plates[0].cop(2, 0)));
  o.cop_threshold = 1e4;  // above every load
  d = ComputeForcePlates(s.c3d, "t.c3d", o);
  EXPECT_TRUE(std::isnan(d.plates[0].cop(2, 1)));
  const TimeTable t = TimeTableOfForcePlates(d, {ForcePlatePoint::kCop, LengthUnit::kMillimetre});
  ASSERT_EQ(t.labels.size(), 9u);
  EXPECT_EQ(t.labels[0], "f1_1");
  EXPECT_EQ(t.labels[4], "p1_2");
  EXPECT_EQ(t.labels[8], "m1_3");
  // No load where the COP is undefined, applied at the centre.
  EXPECT_EQ(t.values(2, 2), 0.0);
  EXPECT_NEAR(t.values(2, 3), 1000 * s.c.x(), 1e-9);
  o.cop_threshold = -1;
  EXPECT_TRUE(
      ThrowsErrorWith([&] { ComputeForcePlates(s.c3d, "t.c3d", o); }, {"t.c3d", "cop_threshold"}));
}

TEST(ForcePlates, BadParametersAreNamed) {
  SyntheticPlate s = MakePlate(2, 4, 5u);
  C3dData c = s.c3d;
  c.force_platforms[0].type = 5;
  EXPECT_TRUE(ThrowsErrorWith([&] { ComputeForcePlates(c, "x.c3d"); },
                              {"x.c3d", "FORCE_PLATFORM:TYPE", "platform 1", "5"}));
  c = s.c3d;
  c.force_platforms[0].channels.resize(5);
  EXPECT_TRUE(ThrowsErrorWith([&] { ComputeForcePlates(c, "x.c3d"); },
                              {"FORCE_PLATFORM:CHANNEL", "5 channels", "needs 6"}));
  c = s.c3d;
  c.force_platforms[0].channels[2] = -1;
  EXPECT_TRUE(ThrowsErrorWith([&] { ComputeForcePlates(c, "x.c3d"); },
                              {"FORCE_PLATFORM:CHANNEL", "unassigned"}));
  c = s.c3d;
  c.force_platforms[0].type = 4;
  EXPECT_TRUE(ThrowsErrorWith([&] { ComputeForcePlates(c, "x.c3d"); },
                              {"FORCE_PLATFORM:CAL_MATRIX", "6 x 6"}));
  c = s.c3d;
  c.analog.units[4] = "V";
  EXPECT_TRUE(ThrowsErrorWith([&] { ComputeForcePlates(c, "x.c3d"); },
                              {"ANALOG:UNITS", "channel 5", "'V'", "moment"}));
  c = s.c3d;
  c.force_platforms[0].corners.setZero();
  EXPECT_TRUE(ThrowsErrorWith([&] { ComputeForcePlates(c, "x.c3d"); },
                              {"FORCE_PLATFORM:CORNERS", "platform 1"}));
}

TEST(ForcePlates, SurvivesTheC3dRoundTrip) {
  const SyntheticPlate s = MakePlate(2, 8, 11u);
  C3dData c = s.c3d;
  c.markers.rate = 250.0;
  c.markers.labels = {"M1"};
  c.markers.time = VectorX::LinSpaced(2, 0.0, 0.004);
  c.markers.frame_numbers = Eigen::VectorXi::LinSpaced(2, 1, 2);
  c.markers.positions = MatrixX::Constant(2, 3, 0.1);
  const C3dData back =
      ReadC3d(EncodeC3d(c, {C3dProcessor::kIntel, true, LengthUnit::kMillimetre, 4}), "round.c3d");
  const ForcePlateData a = ComputeForcePlates(c, "a"), b = ComputeForcePlates(back, "b");
  ASSERT_EQ(b.plates.size(), 1u);
  // Float storage: single precision.
  EXPECT_LT((a.plates[0].force - b.plates[0].force).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((a.plates[0].cop - b.plates[0].cop).cwiseAbs().maxCoeff(), 1e-5);
}

// OpenSim's reference exports of walking5.c3d (made with MATLAB scripts): force at the plate
// centre with its moment, and force at the COP with the free moment; N, mm, N mm.
void CompareWithReference(const char* reference, ForcePlatePoint point) {
  MOTID_SHARED_FILE_OR_SKIP(c3d_path, "data/mocap/opensim-c3d-walking5/walking5.c3d");
  MOTID_SHARED_FILE_OR_SKIP(ref_path, std::string("data/mocap/opensim-c3d-walking5/") + reference);
  const C3dData c3d = ReadC3d(c3d_path);
  const ForcePlateData d = ComputeForcePlates(c3d, c3d_path.string());
  ASSERT_EQ(d.plates.size(), 2u);
  const TimeTable ours = TimeTableOfForcePlates(d, {point, C3dPointUnit(c3d)});
  const TimeTable ref = ReadOpenSimTable(ref_path);
  ASSERT_EQ(ref.num_columns(), 18);
  ASSERT_GT(ref.num_rows(), 80);
  double worst = 0.0;
  for (int r = 0; r < ref.num_rows(); ++r) {
    const Eigen::Index k = std::llround(ref.time[r] * c3d.analog.rate);
    ASSERT_LT(k, ours.time.size());
    ASSERT_NEAR(ours.time[k], ref.time[r], 1e-9);
    for (int col = 0; col < ref.num_columns(); ++col) {
      const int ours_col = ours.Find(ref.labels[static_cast<std::size_t>(col)]);
      ASSERT_GE(ours_col, 0) << ref.labels[static_cast<std::size_t>(col)];
      const double want = ref.values(r, col), got = ours.values(k, ours_col);
      const double rel = std::abs(got - want) / std::max(1.0, std::abs(want));
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-6) << reference << " t=" << ref.time[r] << " "
                           << ref.labels[static_cast<std::size_t>(col)] << " got " << got
                           << " want " << want;
    }
  }
  std::cout << reference << ": worst relative difference " << worst << "\n";
}

TEST(ForcePlates, Walking5AtThePlateCentreMatchesOpenSim) {
  CompareWithReference("std_walking5_grfs.sto", ForcePlatePoint::kOrigin);
}

TEST(ForcePlates, Walking5AtTheCopMatchesOpenSim) {
  CompareWithReference("std_cop_walking5_grfs.sto", ForcePlatePoint::kCop);
}

}  // namespace
}  // namespace motid
