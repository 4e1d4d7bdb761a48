#include "motid/dynamics/dynamics_report.h"

#include <string>
#include <vector>

#include "motid/io/opensim_table.h"

namespace motid {

namespace {

TimeTable Table(const std::string& name, const VectorX& time,
                const std::vector<std::string>& labels, const MatrixX& values) {
  TimeTable t;
  t.name = name;
  t.time = time;
  t.labels = labels;
  t.values = values;
  t.in_degrees = false;
  return t;
}

}  // namespace

void WriteDynamicsTables(const std::filesystem::path& out, const TrialDynamicsResult& r) {
  std::vector<std::string> power_labels,
      residual_labels = {"residual_fx", "residual_fy", "residual_fz",
                         "residual_mx", "residual_my", "residual_mz"};
  for (const std::string& c : r.coordinate_names) power_labels.push_back(c + "_power");
  WriteOpenSimTable(
      out / "inverse_dynamics.sto",
      Table("Inverse Dynamics Generalized Forces", r.time, r.ForceLabels(), r.generalized_forces));
  WriteOpenSimTable(out / "joint_powers.sto",
                    Table("Joint Powers", r.time, power_labels, r.powers));
  MatrixX residuals(r.time.size(), 6);
  residuals << r.residual_force, r.residual_moment;
  WriteOpenSimTable(out / "residuals.sto",
                    Table("Root Residuals", r.time, residual_labels, residuals));
}

void WriteResidualReductionTables(const std::filesystem::path& out, const TrialDynamicsResult& r,
                                  const ResidualReductionResult& red) {
  const std::vector<std::string> labels = {"residual_fx", "residual_fy", "residual_fz",
                                           "residual_mx", "residual_my", "residual_mz"};
  MatrixX residuals(r.time.size(), 6);
  residuals << red.force_after, red.moment_after;
  WriteOpenSimTable(out / "residuals_reduced.sto",
                    Table("Root Residuals after reduction", r.time, labels, residuals));
  WriteOpenSimTable(out / "coordinates_reduced.sto", Table("Coordinates after residual reduction",
                                                           r.time, r.coordinate_names, red.q));
}

}  // namespace motid
