#include "motid/cmtm/jacobian_table.h"

#include <sstream>

#include "motid/cmtm/data.h"
#include "motid/core/error.h"
#include "motid/core/format.h"
#include "motid/model/coordinate_names.h"

namespace motid {

namespace {

// Column names: [q | qd | qdd] (or [theta | psi | psidot]) per coordinate.
std::vector<std::string> ColumnNames(const Model& model, JacobianVariables vars) {
  const char* names[2][3] = {{"q", "qd", "qdd"}, {"theta", "psi", "psidot"}};
  const int form = vars == JacobianVariables::kCoordinates ? 0 : 1;
  const std::vector<std::string> coordinates = CoordinateNames(model);
  std::vector<std::string> out;
  for (int b = 0; b < 3; ++b)
    for (const std::string& c : coordinates) out.push_back(std::string(names[form][b]) + ":" + c);
  return out;
}

std::vector<std::string> RowNames(const Model& model, JacobianOf of, int link) {
  std::vector<std::string> out;
  const char* axes[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  auto six = [&](const std::string& prefix) {
    for (const char* a : axes) out.push_back(prefix + "." + a);
  };
  const std::vector<std::string> coordinates = CoordinateNames(model);
  switch (of) {
    case JacobianOf::kTorque:
      for (const std::string& c : coordinates) out.push_back("tau:" + c);
      break;
    case JacobianOf::kTorqueRow:
      for (int k = 0; k < model.link(link).nv; ++k)
        out.push_back("tau:" + coordinates[model.link(link).idx_v + k]);
      break;
    case JacobianOf::kLinkMotion:
      six("dalpha");
      six("dv");
      six("dvdot");
      break;
    case JacobianOf::kLinkForce:
      six("df");
      break;
    case JacobianOf::kJointForce:
      six("df_joint");
      break;
  }
  return out;
}

std::string Quoted(const std::string& x) { return "\"" + x + "\""; }

}  // namespace

JacobianTable JacobianTableAt(const Model& model, const VectorX& q, const VectorX& qd,
                              const VectorX& qdd, JacobianOf of, int link, JacobianVariables vars) {
  const int nv = model.nv();
  Data d(model);
  const JacobianTermsKind kind =
      of == JacobianOf::kLinkMotion ? JacobianTermsKind::kKinematics : JacobianTermsKind::kDynamics;
  ComputeJacobianTerms(model, q, qd, qdd, kind, &d);
  JacobianTable t;
  MatrixX& J = t.matrix;
  switch (of) {
    case JacobianOf::kTorque:
      J.resize(nv, 3 * nv);
      GetTorqueJacobian(model, &d, vars, J);
      break;
    case JacobianOf::kTorqueRow:
      J.resize(model.link(link).nv, 3 * nv);
      GetTorqueJacobianRows(model, d, link, vars, J);
      break;
    case JacobianOf::kLinkMotion:
      J.resize(18, 3 * nv);
      GetLinkMotionJacobian(model, d, link, vars, J);
      break;
    case JacobianOf::kLinkForce:
      J.resize(6, 3 * nv);
      GetLinkForceJacobian(model, d, link, vars, J);
      break;
    case JacobianOf::kJointForce:
      J.resize(6, 3 * nv);
      GetJointForceJacobian(model, d, link, vars, J);
      break;
  }
  if (!J.allFinite()) throw ComputationError("the Jacobian has non-finite entries at this state");
  t.rows = RowNames(model, of, link);
  t.columns = ColumnNames(model, vars);
  return t;
}

std::string JacobianCsv(const JacobianTable& t) {
  std::ostringstream s;
  s << "row";
  for (const std::string& c : t.columns) s << "," << c;
  s << "\n";
  for (int i = 0; i < t.matrix.rows(); ++i) {
    s << t.rows[i];
    for (int j = 0; j < t.matrix.cols(); ++j) s << "," << FormatShortest(t.matrix(i, j));
    s << "\n";
  }
  return s.str();
}

std::string JacobianJson(const JacobianTable& t, const std::string& model_name, int nv,
                         JacobianVariables vars) {
  const MatrixX& J = t.matrix;
  std::ostringstream s;
  s << "{\n  \"model\": " << Quoted(model_name) << ",\n  \"nv\": " << nv << ",\n  \"variables\": "
    << Quoted(vars == JacobianVariables::kCoordinates ? "coordinates" : "tangent")
    << ",\n  \"rows\": [";
  for (size_t i = 0; i < t.rows.size(); ++i) s << (i ? ", " : "") << Quoted(t.rows[i]);
  s << "],\n  \"columns\": [";
  for (size_t i = 0; i < t.columns.size(); ++i) s << (i ? ", " : "") << Quoted(t.columns[i]);
  s << "],\n  \"matrix\": [\n";
  for (int i = 0; i < J.rows(); ++i) {
    s << "    [";
    for (int j = 0; j < J.cols(); ++j) s << (j ? ", " : "") << FormatShortest(J(i, j));
    s << "]" << (i + 1 < J.rows() ? "," : "") << "\n";
  }
  s << "  ]\n}\n";
  return s.str();
}

}  // namespace motid
