// The scenes of `motid render` (trajectory columns, the measured frame of an instant, stills and
// videos) and the per-column plot grids of the commands.
#include "motid/viz/scene.h"

#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/model/coordinate_names.h"
#include "motid/viz/column_plots.h"
#include "test_util.h"

namespace motid {
namespace {

TimeTable TableOf(const std::vector<std::string>& labels, int rows) {
  TimeTable t;
  t.labels = labels;
  t.time = VectorX::LinSpaced(rows, 0.0, 0.1 * (rows - 1));
  t.values = MatrixX::Zero(rows, static_cast<Eigen::Index>(labels.size()));
  return t;
}

TEST(CoordinateColumns, FindsJointNamesPrefixedNamesOrNumberedColumns) {
  const Model model = MakeSerialRevoluteChain(3, 1);
  const std::vector<std::string> names = CoordinateNames(model);
  const TimeTable named = TableOf({"other", names[2], "q:" + names[0], names[1]}, 2);
  EXPECT_EQ(CoordinateColumns(model, named, "t.csv"), (std::vector<int>{2, 3, 1}));
  const TimeTable numbered = TableOf({"q2", "q0", "q1"}, 2);
  EXPECT_EQ(CoordinateColumns(model, numbered, "t.csv"), (std::vector<int>{1, 2, 0}));
  const TimeTable partial = TableOf({names[0], names[1]}, 2);
  try {
    CoordinateColumns(model, partial, "t.csv");
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv: no column for coordinate '" + names[2]),
              std::string::npos)
        << e.what();
  }
}

TEST(ReadSceneTrajectory, ConvertsDegreesOfAngularColumnsAndNamesMissingValues) {
  const Model model = MakeSerialRevoluteChain(2, 1);
  const std::vector<std::string> names = CoordinateNames(model);
  const std::filesystem::path dir = testing::ScratchFolder();
  const std::string path = (dir / "motion.mot").string();
  {
    std::ofstream f(path);
    f << "motion\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
      << "time\t" << names[0] << "\t" << names[1] << "\n0\t90\t-45\n0.1\t180\t0\n";
  }
  const SceneTrajectory t = ReadSceneTrajectory(model, path, "--trajectory");
  ASSERT_EQ(t.q.size(), 2u);
  EXPECT_NEAR(t.q[0][0], M_PI / 2, 1e-12);
  EXPECT_NEAR(t.q[0][1], -M_PI / 4, 1e-12);
  EXPECT_NEAR(t.q[1][0], M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(t.time[1], 0.1);
  try {
    ReadSceneTrajectory(model, (dir / "motion.txt").string(), "--trajectory");
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--trajectory: '"), std::string::npos) << e.what();
  }
}

TEST(NearestFrame, IsTheClosestSampleWithinHalfAPeriod) {
  MarkerTrajectories m;
  m.labels = {"A"};
  m.rate = 10.0;
  m.time = VectorX::LinSpaced(4, 0.0, 0.3);
  m.positions = MatrixX::Zero(4, 3);
  EXPECT_EQ(NearestFrame(m, 0.0), 0);
  EXPECT_EQ(NearestFrame(m, 0.14), 1);
  EXPECT_EQ(NearestFrame(m, 0.16), 2);
  EXPECT_EQ(NearestFrame(m, 0.34), 3);
  EXPECT_EQ(NearestFrame(m, 0.36), -1);
  EXPECT_EQ(NearestFrame(m, -0.06), -1);
}

TEST(RenderScene, WritesAStillOfTheRequestedSize) {
  const Model model = MakeSerialRevoluteChain(3, 2);
  SceneOptions o;
  o.q = VectorX::Constant(model.nv(), 0.3);
  o.width = 320;
  o.height = 240;
  o.output = (testing::ScratchFolder() / "still.png").string();
  EXPECT_FALSE(o.video());
  const SceneResult r = RenderScene(model, o);
  EXPECT_EQ(r.line, o.output + " 320x240 PNG");
  const Image back = testing::ReadBack(o.output);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 240);
}

TEST(ColumnPlots, WritesOneGridAndRejectsCurvesOfTheWrongSize) {
  const VectorX t = VectorX::LinSpaced(50, 0.0, 1.0);
  ColumnCurves a;
  a.label = "a";
  a.values = MatrixX::Random(50, 3);
  ColumnPlotOptions o;
  o.panel_titles = {"j1", "j2", "j3"};
  o.y_labels = {"value [1]"};
  o.width = 300;
  o.height = 200;
  o.columns = 3;
  const std::string path = (testing::ScratchFolder() / "grid.png").string();
  WriteColumnPlots(path, t, {a}, o);
  const Image back = testing::ReadBack(path);
  EXPECT_GE(back.width, 900);
  EXPECT_GE(back.height, 200);
  o.panel_titles.pop_back();
  EXPECT_THROW(WriteColumnPlots(path, t, {a}, o), Error);
}

}  // namespace
}  // namespace motid
