// The coefficients file of a designed trajectory: its rows are the trajectory's own coefficients,
// read back from the text to the last bit.
#include "motid/excite/excitation_report.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "motid/bspline/fourier_trajectory.h"
#include "motid/core/format.h"
#include "motid/model/builders.h"
#include "motid/model/coordinate_names.h"

namespace motid {
namespace {

// The numbers of the "  - [a, b, ...]" rows under "coefficients:".
std::vector<std::vector<double>> CoefficientRows(const std::string& yaml) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(yaml);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "coefficients:") {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("  - [", 0) != 0) break;
    rows.emplace_back(ParseNumbers(line.substr(5, line.size() - 6), "row"));
  }
  return rows;
}

TEST(ExcitationCoefficientsYaml, RowsAreTheFourierCoefficientsOfEachJoint) {
  const Model model = MakeSerialRevoluteChain(2, 3);
  FourierOptions o;
  o.dof = 2;
  o.num_harmonics = 3;
  const FourierTrajectory trajectory(o);
  VectorX params(trajectory.num_parameters());
  for (Eigen::Index k = 0; k < params.size(); ++k) params[k] = 0.1 * k - 1.0 / 3.0;
  const std::string yaml =
      ExcitationCoefficientsYaml(model, "header line", 10.0, trajectory, params);
  EXPECT_EQ(yaml.rfind("# header line\n", 0), 0u);
  const std::vector<std::string> names = CoordinateNames(model);
  EXPECT_NE(yaml.find("joints: [" + names[0] + ", " + names[1] + "]"), std::string::npos);
  EXPECT_NE(yaml.find("kind: fourier\n"), std::string::npos);
  EXPECT_NE(yaml.find("harmonics: 3\n"), std::string::npos);
  EXPECT_NE(yaml.find("duration: 10\n"), std::string::npos);
  const MatrixX c = trajectory.Coefficients(params);
  const std::vector<std::vector<double>> rows = CoefficientRows(yaml);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(c.rows()));
  for (Eigen::Index j = 0; j < c.rows(); ++j) {
    ASSERT_EQ(rows[j].size(), static_cast<std::size_t>(c.cols()));
    for (Eigen::Index k = 0; k < c.cols(); ++k) EXPECT_EQ(rows[j][k], c(j, k));
  }
}

}  // namespace
}  // namespace motid
