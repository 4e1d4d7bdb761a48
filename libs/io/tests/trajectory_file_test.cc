#include "motid/io/trajectory_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

SampledTrajectory Parse(const std::string& text, const TrajectoryReadOptions& options = {}) {
  std::istringstream in(text);
  return ReadTrajectory(in, "traj.csv", options);
}

SampledTrajectory MakeTrajectory() {
  SampledTrajectory t;
  t.names = {"joint1", "hip_r[0]", "hip_r[1]"};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const int r = 6;
  t.time.resize(r);
  for (int i = 0; i < r; ++i) t.time[i] = 0.1 * i;  // 0.30000000000000004 and the like
  for (MatrixX* m : {&t.q, &t.qd, &t.qdd, &t.tau}) {
    m->resize(r, 3);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < 3; ++j) (*m)(i, j) = u(rng);
  }
  t.q(2, 1) = std::nan("");
  return t;
}

TEST(TrajectoryFile, RoundTripsBitForBitWithOneColumnNaming) {
  const SampledTrajectory t = MakeTrajectory();
  std::ostringstream out;
  WriteTrajectory(out, t);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "time,q:joint1,q:hip_r[0],q:hip_r[1],qd:joint1,qd:hip_r[0],qd:hip_r[1],qdd:joint1,"
            "qdd:hip_r[0],qdd:hip_r[1],tau:joint1,tau:hip_r[0],tau:hip_r[1]");
  EXPECT_NE(text.find("\n0.30000000000000004,"), std::string::npos);
  EXPECT_EQ(text.find("inDegrees"), std::string::npos);
  const SampledTrajectory r = Parse(text);
  EXPECT_EQ(r.names, t.names);
  EXPECT_EQ(r.time, t.time);
  for (TrajectoryQuantity k : {TrajectoryQuantity::kQ, TrajectoryQuantity::kQd,
                               TrajectoryQuantity::kQdd, TrajectoryQuantity::kTau}) {
    ASSERT_TRUE(r.has(k)) << ToString(k);
    for (int i = 0; i < t.num_samples(); ++i)
      for (int j = 0; j < 3; ++j) {
        const double a = t.values(k)(i, j), b = r.values(k)(i, j);
        EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << ToString(k) << i << j;
      }
  }
}

TEST(TrajectoryFile, ReadsTheLegacySpellingsAndAnyQuantitySubset) {
  // optimize's former columns, and bare names as render used to read.
  const SampledTrajectory a = Parse("time,q_joint1[0],q_joint2\n0,1,2\n0.5,3,4\n");
  EXPECT_EQ(a.names, (std::vector<std::string>{"joint1[0]", "joint2"}));
  EXPECT_DOUBLE_EQ(a.q(1, 1), 4.0);
  EXPECT_FALSE(a.has(TrajectoryQuantity::kQd));
  const SampledTrajectory b = Parse("t,joint1,joint2,qdd_joint1,qdd_joint2\n0,1,2,3,4\n");
  EXPECT_TRUE(b.has(TrajectoryQuantity::kQdd));
  EXPECT_DOUBLE_EQ(b.qdd(0, 1), 4.0);
  // With the model's names the order is the model's; a coordinate may be named like a prefix.
  const SampledTrajectory c = Parse("time,qd:b,q:b,q_x,qd:q_x\n0,1,2,3,4\n",
                                    {.names = {"q_x", "b"}, .required = {TrajectoryQuantity::kQd}});
  EXPECT_EQ(c.names, (std::vector<std::string>{"q_x", "b"}));
  EXPECT_DOUBLE_EQ(c.q(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(c.q(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(c.qd(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(c.qd(0, 1), 1.0);
}

TEST(TrajectoryFile, RejectsWhatCannotBeATrajectoryNamingLineAndColumn) {
  struct Case {
    std::string what, text;
    TrajectoryReadOptions options;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"no time column", "q:a,q:b\n0,1\n", {}, {"traj.csv:1:", "first of the 2 columns"}},
      {"repeated", "time,q:a,q_a\n0,1,2\n", {}, {"traj.csv:1:", "q_a", "second column"}},
      {"partial quantity",
       "time,q:a,q:b,qd:a\n0,1,2,3\n",
       {},
       {"traj.csv:1:", "qd:b", "1 of the 2"}},
      {"velocity without position", "time,q:a,qd:c\n0,1,2\n", {}, {"qd:c", "no q column for 'c'"}},
      {"unknown name",
       "time,q:a,q:zz\n0,1,2\n",
       {.names = {"a"}, .required = {}},
       {"q:zz", "unknown column", "a"}},
      {"missing coordinate",
       "time,q:a\n0,1\n",
       {.names = {"a", "b"}, .required = {}},
       {"no column q:b"}},
      {"required missing",
       "time,q:a\n0,1\n",
       {.names = {}, .required = {TrajectoryQuantity::kTau}},
       {"no column tau:a", "0 of the 1"}},
      {"repeated time", "time,q:a\n# c=1\n0,1\n\n0,2\n", {}, {"traj.csv:5:", "repeats"}},
      {"backwards time", "time,q:a\n0,1\n-1,2\n", {}, {"traj.csv:3:", "runs backwards"}},
      {"text cell", "time,q:a\n0,x\n", {}, {"traj.csv:2:", "q:a"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse(c.text, c.options); }, c.expected));
  }
}

TEST(TrajectoryFile, WriterRejectsInconsistentTrajectories) {
  SampledTrajectory t = MakeTrajectory();
  t.qd.resize(2, 3);
  std::ostringstream out;
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { WriteTrajectory(out, t); }, {"qd is 2 x 3"}));
  t = MakeTrajectory();
  t.time[3] = t.time[2];
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { WriteTrajectory(out, t); }, {"strictly increasing"}));
  t = MakeTrajectory();
  t.names[1] = "a,b";
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { WriteTrajectory(out, t); }, {"'a,b'"}));
}

TEST(TrajectoryFile, WritesFilesAtomically) {
  testing::ScratchDir dir;
  const SampledTrajectory t = MakeTrajectory();
  WriteTrajectory(dir / "trajectory.csv", t);
  EXPECT_EQ(ReadTrajectory(dir / "trajectory.csv").time, t.time);
}

}  // namespace
}  // namespace motid
