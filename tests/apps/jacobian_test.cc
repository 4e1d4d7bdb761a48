// App tests of `motid jacobian`, and eval and jacobian on URDF models.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/trc.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

TEST_F(AppTest, JacobianJsonMatchesLibraryAndCsvHasNamedColumns) {
  const Model model = MakeHumanoid();
  const VectorX q = SampleState(model.nv(), 0.4, 0.3);
  const VectorX qd = SampleState(model.nv(), 1.2, 2.0);
  const VectorX qdd = SampleState(model.nv(), 2.5, 4.0);
  const RunResult r = Run({"jacobian", "--model", "humanoid", "--q", Join(q), "--qd", Join(qd),
                           "--qdd", Join(qdd), "--format", "json", "--out", (dir_ / "j").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  Data data(model);
  ComputeJacobianTerms(model, q, qd, qdd, JacobianTermsKind::kDynamics, &data);
  MatrixX expected(model.nv(), 3 * model.nv());
  GetTorqueJacobian(model, &data, JacobianVariables::kCoordinates, expected);
  ASSERT_EQ(json["matrix"].size(), static_cast<std::size_t>(model.nv()));
  for (int i = 0; i < model.nv(); ++i) {
    const VectorX row = ToVector(json["matrix"][i]);
    EXPECT_LE((row - expected.row(i).transpose()).norm(), 1e-12 * (1.0 + expected.norm()));
  }
  EXPECT_EQ(json["columns"][0].as<std::string>(), "q:root[0]");
  EXPECT_TRUE(fs::exists(dir_ / "j" / "jacobian.json"));

  const RunResult csv = Run({"jacobian", "--model", "serial3", "--of", "link-motion", "--link",
                             "link3", "--wrt", "tangent"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "row,theta:joint1,theta:joint2,theta:joint3,psi:joint1,psi:joint2,psi:joint3,"
            "psidot:joint1,psidot:joint2,psidot:joint3");
  EXPECT_EQ(CountLines(csv.out), 19);
}

TEST_F(AppTest, JacobianBadInput) {
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--of", "link-force"}), {"--link"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--of", "link-force", "--link", "x"}),
                 {"--link", "'x'"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--of", "speed"}), {"--of", "speed"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--wrt", "q"}), {"--wrt"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--q", "1,2"}), {"--q", "3"});
  ExpectBadInput(Run({"jacobian", "--model", "missing.urdf"}), {"--model", "missing.urdf"});
}

TEST_F(AppTest, EvalAndJacobianReadUrdf) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const std::string urdf = (fs::path(root) / "data" / "models" / "arm6.urdf").string();
  const RunResult eval = Run({"eval", "--model", urdf, "--format", "json"});
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_EQ(YAML::Load(eval.out)["model"]["nv"].as<int>(), 6);
  const RunResult jac =
      Run({"jacobian", "--model", urdf, "--of", "link-motion", "--link", "tool0"});
  ASSERT_EQ(jac.exit_code, 0) << jac.err;
  EXPECT_EQ(CountLines(jac.out), 19);
  ExpectBadInput(Run({"eval", "--model", (dir_ / "none.urdf").string()}), {"--model", "none.urdf"});
}

}  // namespace
}  // namespace motid::testing
