#include "motid/excite/excitation_report.h"

#include <sstream>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/core/format.h"
#include "motid/model/coordinate_names.h"

namespace motid {

std::string ExcitationCoefficientsYaml(const Model& model, const std::string& header,
                                       double duration, const JointTrajectory& trajectory,
                                       const VectorX& params) {
  std::ostringstream y;
  const std::vector<std::string> names = CoordinateNames(model);
  y << "# " << header << "\n";
  y << "joints: [";
  for (std::size_t j = 0; j < names.size(); ++j) y << (j ? ", " : "") << names[j];
  y << "]\nduration: " << FormatShortest(duration) << "\n";
  MatrixX c;
  if (const auto* f = dynamic_cast<const FourierTrajectory*>(&trajectory)) {
    y << "kind: fourier\n";
    y << "# q_j(t) = q0_j + sum_l a_jl / (w l) sin(w l t) - b_jl / (w l) cos(w l t)\n";
    y << "harmonics: " << f->num_harmonics() << "\n";
    y << "base_frequency_rad_s: " << FormatShortest(f->base_frequency()) << "\n";
    y << "# one row per joint: [q0, a_1 .. a_L, b_1 .. b_L]\n";
    c = f->Coefficients(params);
  } else if (const auto* b = dynamic_cast<const BSplineTrajectory*>(&trajectory)) {
    y << "kind: bspline\ndegree: " << b->degree() << "\nspacing: " << FormatShortest(b->spacing())
      << "\n# one row per joint: all control points c_0 .. c_n-1 (uniform knots, clamped ends)\n";
    c = b->Coefficients(params);
  }
  y << "coefficients:\n";
  for (Eigen::Index j = 0; j < c.rows(); ++j) {
    y << "  - [";
    for (Eigen::Index k = 0; k < c.cols(); ++k) y << (k ? ", " : "") << FormatShortest(c(j, k));
    y << "]\n";
  }
  y << "parameters: [";
  for (Eigen::Index k = 0; k < params.size(); ++k)
    y << (k ? ", " : "") << FormatShortest(params[k]);
  y << "]\n";
  return y.str();
}

}  // namespace motid
