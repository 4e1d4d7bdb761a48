#include "identify_command.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <Eigen/LU>

#include "json_writer.h"
#include "motid/ident/base_parameters.h"
#include "motid/ident/consistent.h"
#include "motid/ident/estimation.h"
#include "motid/ident/signal.h"
#include "motid/io/csv.h"
#include "motid/model/urdf.h"
#include "motid/viz/plot.h"
#include "version.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "identify";

// ---- reading the logs ----

/// Samples of one run, joint-side after the transmission, one row per sample.
struct Signals {
  VectorX t;
  MatrixX q, qd, tau;  // qd may be empty
};

std::string ReadText(const fs::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot read " + what + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool ParseCell(const std::string& cell, double* value) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  *value = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',' || c == ';' || c == '\t' || c == ' ') {
      if (!cell.empty()) cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  if (!cell.empty()) cells.push_back(cell);
  return cells;
}

/// A table of numbers with `columns` columns and an optional header row (a first line that is
/// not all numbers). Non-finite cells are errors naming the file, line and column.
MatrixX ReadNumberTable(const fs::path& path, int columns, const std::string& what) {
  std::istringstream in(ReadText(path, what));
  std::vector<double> values;
  int line_number = 0, rows = 0;
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.empty() || cells[0][0] == '#') continue;
    std::vector<double> row(cells.size());
    bool numeric = true;
    for (std::size_t k = 0; k < cells.size(); ++k)
      numeric = numeric && ParseCell(cells[k], &row[k]);
    if (first && !numeric) {  // header row
      first = false;
      if (static_cast<int>(cells.size()) != columns)
        throw Error(path.string() + ":" + std::to_string(line_number) + ": " +
                    std::to_string(cells.size()) + " columns in the header, expected " +
                    std::to_string(columns) + " (one per joint)");
      continue;
    }
    first = false;
    if (static_cast<int>(cells.size()) != columns)
      throw Error(path.string() + ":" + std::to_string(line_number) + ": " +
                  std::to_string(cells.size()) + " values, expected " + std::to_string(columns) +
                  " (one per joint)");
    for (int k = 0; k < columns; ++k) {
      if (!ParseCell(cells[k], &row[k]))
        throw Error(path.string() + ":" + std::to_string(line_number) + ": column " +
                    std::to_string(k + 1) + ": '" + cells[k] + "' is not a number");
      if (!std::isfinite(row[k]))
        throw Error(path.string() + ":" + std::to_string(line_number) + ": column " +
                    std::to_string(k + 1) + ": NaN or infinite sample");
      values.push_back(row[k]);
    }
    ++rows;
  }
  MatrixX out(rows, columns);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < columns; ++k) out(r, k) = values[static_cast<std::size_t>(r) * columns + k];
  return out;
}

/// One number per line, sample-major with `per_sample` numbers per sample.
MatrixX ReadStacked(const fs::path& path, int per_sample, const std::string& what) {
  const MatrixX column = ReadNumberTable(path, 1, what);
  if (column.rows() % per_sample != 0)
    throw Error(path.string() + ": " + std::to_string(column.rows()) +
                " numbers are not whole samples of " + std::to_string(per_sample) + " joints");
  MatrixX out(column.rows() / per_sample, per_sample);
  for (Eigen::Index r = 0; r < out.rows(); ++r)
    for (int k = 0; k < per_sample; ++k) out(r, k) = column(r * per_sample + k, 0);
  return out;
}

std::vector<std::string> JointNames(const Model& model) {
  std::vector<std::string> names;
  for (const Link& l : model.links())
    for (int k = 0; k < l.nv; ++k)
      names.push_back(l.nv == 1 ? l.joint_name : l.joint_name + "[" + std::to_string(k) + "]");
  return names;
}

Signals ReadCsvSignals(const fs::path& path, const Model& model) {
  const TimeTable table = ReadCsv(path);
  const std::vector<std::string> joints = JointNames(model);
  const int nv = model.nv();
  std::vector<int> q(nv, -1), qd(nv, -1), tau(nv, -1);
  for (int c = 0; c < table.num_columns(); ++c) {
    const std::string& label = table.labels[c];
    const std::size_t colon = label.find(':');
    const std::string kind = colon == std::string::npos ? "" : label.substr(0, colon);
    const std::string joint = colon == std::string::npos ? "" : label.substr(colon + 1);
    const auto it = std::find(joints.begin(), joints.end(), joint);
    std::vector<int>* target = kind == "q"     ? &q
                               : kind == "qd"  ? &qd
                               : kind == "tau" ? &tau
                                               : nullptr;
    if (target == nullptr || it == joints.end()) {
      std::string list;
      for (const std::string& j : joints) list += (list.empty() ? "" : ", ") + j;
      throw Error(path.string() + ": unknown column '" + label +
                  "' (expected q:<joint>, qd:<joint> or tau:<joint> for the joints " + list + ")");
    }
    (*target)[it - joints.begin()] = c;
  }
  for (int j = 0; j < nv; ++j) {
    if (q[j] < 0) throw Error(path.string() + ": no column q:" + joints[j]);
    if (tau[j] < 0) throw Error(path.string() + ": no column tau:" + joints[j]);
  }
  const bool has_qd = std::find(qd.begin(), qd.end(), -1) == qd.end();
  const int n = table.num_rows();
  Signals s{table.time, MatrixX(n, nv), has_qd ? MatrixX(n, nv) : MatrixX(), MatrixX(n, nv)};
  for (int r = 0; r < n; ++r) {
    if (!std::isfinite(table.time[r]))
      throw Error(path.string() + ": data row " + std::to_string(r + 1) + ": time is missing");
    for (int j = 0; j < nv; ++j) {
      const auto get = [&](int column) {
        const double v = table.values(r, column);
        if (!std::isfinite(v))
          throw Error(path.string() + ": data row " + std::to_string(r + 1) +
                      " (t = " + std::to_string(table.time[r]) + " s): column '" +
                      table.labels[column] + "' is missing, NaN or infinite");
        return v;
      };
      s.q(r, j) = get(q[j]);
      s.tau(r, j) = get(tau[j]);
      if (has_qd) s.qd(r, j) = get(qd[j]);
    }
  }
  return s;
}

Signals ReadSignals(const IdentifyData& d, const Model& model) {
  if (d.layout == IdentifyData::Layout::kCsv) return ReadCsvSignals(d.csv, model);
  const int nv = model.nv();
  const auto read = [&](const fs::path& p, const std::string& what) {
    return d.layout == IdentifyData::Layout::kTables ? ReadNumberTable(p, nv, what)
                                                     : ReadStacked(p, nv, what);
  };
  Signals s;
  s.q = read(d.q, "joint positions");
  s.tau = read(d.tau, "torques");
  if (!d.qd.empty()) s.qd = read(d.qd, "joint velocities");
  const auto mismatch = [&](const fs::path& other, Eigen::Index rows) {
    if (rows != s.q.rows())
      throw Error(other.string() + ": " + std::to_string(rows) + " samples, but " + d.q.string() +
                  " has " + std::to_string(s.q.rows()));
  };
  mismatch(d.tau, s.tau.rows());
  if (!d.qd.empty()) mismatch(d.qd, s.qd.rows());
  if (!d.time.empty()) {
    const MatrixX t = ReadNumberTable(d.time, 1, "sample times");
    mismatch(d.time, t.rows());
    s.t = t.col(0);
  } else {
    s.t = VectorX::LinSpaced(s.q.rows(), 0.0, static_cast<double>(s.q.rows() - 1) / d.rate_hz);
  }
  return s;
}

// ---- processing ----

struct Processed {
  VectorX t;
  MatrixX q, qd, qdd, tau;
  double rate_hz = 0.0;
  int raw_samples = 0;
};

Processed Process(Signals s, const IdentifyRequest& request, const std::string& what) {
  const IdentifyProcessing& p = request.processing;
  Processed out;
  out.raw_samples = static_cast<int>(s.t.size());
  if (s.t.size() < 3) throw Error(what + ": too short: " + std::to_string(s.t.size()) + " samples");
  for (Eigen::Index i = 1; i < s.t.size(); ++i)
    if (!(s.t[i] > s.t[i - 1]))
      throw Error(what + ": time does not increase at sample " + std::to_string(i + 1) + " (" +
                  std::to_string(s.t[i]) + " s after " + std::to_string(s.t[i - 1]) + " s)");
  if (request.transmission.enabled) {
    // Rows are samples: q = R^-1 q_motor, tau = R^T tau_motor.
    const MatrixX Rinv = request.transmission.R.inverse();
    s.q = s.q * Rinv.transpose();
    s.q.rowwise() += request.transmission.offsets.transpose();
    if (s.qd.size() > 0) s.qd = s.qd * Rinv.transpose();
    s.tau = s.tau * request.transmission.R;
  }
  // Irregular or requested rate: linear resampling onto a uniform grid.
  const Eigen::Index n0 = s.t.size();
  const VectorX dt = s.t.tail(n0 - 1) - s.t.head(n0 - 1);
  const double mean_dt = (s.t[n0 - 1] - s.t[0]) / static_cast<double>(n0 - 1);
  if (p.resample_hz > 0.0 || dt.maxCoeff() > 1.01 * dt.minCoeff()) {
    const double rate = p.resample_hz > 0.0 ? p.resample_hz : 1.0 / mean_dt;
    VectorX t;
    MatrixX all(n0, 3 * s.q.cols());
    all << s.q, s.tau, (s.qd.size() > 0 ? s.qd : MatrixX::Zero(n0, s.q.cols()));
    const MatrixX r = ResampleUniform(s.t, all, rate, &t);
    const Eigen::Index nv = s.q.cols();
    s.q = r.leftCols(nv);
    s.tau = r.middleCols(nv, nv);
    if (s.qd.size() > 0) s.qd = r.rightCols(nv);
    s.t = t;
  }
  if (p.time_begin || p.time_end) {
    Eigen::Index a = 0, b = s.t.size();
    while (a < b && p.time_begin && s.t[a] < *p.time_begin) ++a;
    while (b > a && p.time_end && s.t[b - 1] > *p.time_end) --b;
    if (b - a < 3) throw Error(what + ": fewer than 3 samples in the time range");
    s.t = s.t.segment(a, b - a).eval();
    s.q = s.q.middleRows(a, b - a).eval();
    s.tau = s.tau.middleRows(a, b - a).eval();
    if (s.qd.size() > 0) s.qd = s.qd.middleRows(a, b - a).eval();
  }
  const Eigen::Index n = s.t.size();
  out.rate_hz = static_cast<double>(n - 1) / (s.t[n - 1] - s.t[0]);
  if (p.lowpass_hz > 0.0) {
    const auto sections = DesignButterworthLowPass(p.filter_order, p.lowpass_hz, out.rate_hz);
    s.q = FilterZeroPhase(sections, s.q);
    if (p.filter_torques) s.tau = FilterZeroPhase(sections, s.tau);
    if (s.qd.size() > 0) s.qd = FilterZeroPhase(sections, s.qd);
  }
  if (s.qd.size() == 0) s.qd = Differentiate(s.t, s.q);
  MatrixX qdd = Differentiate(s.t, s.qd);
  if (2 * p.trim + 1 >= n)
    throw Error(what + ": too short: trimming " + std::to_string(p.trim) +
                " samples at each end of " + std::to_string(n) + " leaves nothing");
  const auto finish = [&](const MatrixX& x) {
    return Decimate(Trim(x, p.trim, p.trim), p.decimate);
  };
  MatrixX t = s.t;
  out.t = finish(t).col(0);
  out.q = finish(s.q);
  out.qd = finish(s.qd);
  out.qdd = finish(qdd);
  out.tau = finish(s.tau);
  out.rate_hz /= p.decimate;
  return out;
}

Processed Rows(const Processed& p, Eigen::Index begin, Eigen::Index count) {
  Processed out;
  out.t = p.t.segment(begin, count);
  out.q = p.q.middleRows(begin, count);
  out.qd = p.qd.middleRows(begin, count);
  out.qdd = p.qdd.middleRows(begin, count);
  out.tau = p.tau.middleRows(begin, count);
  out.rate_hz = p.rate_hz;
  out.raw_samples = p.raw_samples;
  return out;
}

/// A friction or rotor-inertia column of a motor that drives several joints.
struct MotorTerm {
  std::string name;
  JointTermKind kind;
  VectorX velocity_map;  ///< u = velocity_map . qd (the motor's velocity in joint units)
  VectorX torque_map;    ///< the column is torque_map * term(u)
};

std::vector<MotorTerm> MotorTerms(const IdentifyRequest& request) {
  std::vector<MotorTerm> terms;
  const IdentifyTransmission& tr = request.transmission;
  if (!tr.enabled || !tr.motor_terms) return terms;
  const RegressorOptions& o = request.regressor;
  for (Eigen::Index k = 0; k < tr.R.rows(); ++k) {
    if ((tr.R.row(k).array() != 0.0).count() < 2) continue;
    const double rkk = tr.R(k, k);
    const VectorX velocity = tr.R.row(k).transpose() / rkk;
    const std::string motor = "motor" + std::to_string(k + 1);
    if (o.viscous_friction)
      terms.push_back({motor + ".fv", JointTermKind::kViscous, velocity, velocity});
    if (o.coulomb_friction)
      terms.push_back({motor + ".fc", JointTermKind::kCoulomb, velocity, velocity});
    if (o.rotor_inertia)
      terms.push_back({motor + ".Ia", JointTermKind::kRotorInertia, velocity, velocity});
  }
  return terms;
}

void MotorColumns(const std::vector<MotorTerm>& terms, double eps, const VectorX& qd,
                  const VectorX& qdd, Eigen::Ref<MatrixX> block) {
  for (std::size_t c = 0; c < terms.size(); ++c) {
    const MotorTerm& t = terms[c];
    double value = 0.0;
    switch (t.kind) {
      case JointTermKind::kViscous:
        value = t.velocity_map.dot(qd);
        break;
      case JointTermKind::kCoulomb:
        value = std::tanh(t.velocity_map.dot(qd) / eps);
        break;
      case JointTermKind::kRotorInertia:
        value = t.velocity_map.dot(qdd);
        break;
      case JointTermKind::kOffset:
        value = 1.0;
        break;
    }
    block.col(static_cast<Eigen::Index>(c)) = t.torque_map * value;
  }
}

/// The standard regressor (with the motor terms last) stacked sample-major, and the torques in
/// the same order.
void Stack(const Model& model, const RegressorOptions& options, const std::vector<MotorTerm>& motor,
           const Processed& d, MatrixX* W, VectorX* tau) {
  const int nv = model.nv();
  const Eigen::Index n = d.t.size();
  RegressorData rd(model, options);
  const int p = rd.num_columns();
  const int m = static_cast<int>(motor.size());
  W->resize(n * nv, p + m);
  tau->resize(n * nv);
  for (Eigen::Index k = 0; k < n; ++k) {
    const VectorX q = d.q.row(k).transpose(), qd = d.qd.row(k).transpose(),
                  qdd = d.qdd.row(k).transpose();
    W->block(k * nv, 0, nv, p) = ComputeRegressor(model, q, qd, qdd, &rd);
    MotorColumns(motor, options.coulomb_velocity, qd, qdd, W->block(k * nv, p, nv, m));
    tau->segment(k * nv, nv) = d.tau.row(k).transpose();
  }
}

/// Base parameters of the model's regressor with the motor terms, from random states.
BaseParameters ModelBaseParameters(const Model& model, const RegressorOptions& options,
                                   const std::vector<MotorTerm>& motor) {
  const int nv = model.nv();
  const int p = NumRegressorColumns(model, options);
  const int m = static_cast<int>(motor.size());
  const int samples = std::max(50, 3 * (p + m) / std::max(nv, 1) + 10);
  RegressorData rd(model, options);
  MatrixX W(static_cast<Eigen::Index>(samples) * nv, p + m);
  VectorX q, qd, qdd;
  for (int s = 0; s < samples; ++s) {
    RandomIdentificationState(model, 7919u + static_cast<std::uint64_t>(s), &q, &qd, &qdd);
    W.block(static_cast<Eigen::Index>(s) * nv, 0, nv, p) = ComputeRegressor(model, q, qd, qdd, &rd);
    MotorColumns(motor, options.coulomb_velocity, qd, qdd,
                 W.block(static_cast<Eigen::Index>(s) * nv, p, nv, m));
  }
  std::vector<std::string> names = RegressorColumnNames(model, options);
  std::vector<int> order = PreferredPivotOrder(model, options);
  for (int c = 0; c < m; ++c) {
    names.push_back(motor[c].name);
    order.push_back(p + c);
  }
  return ComputeBaseParameters(W, names, order);
}

// ---- results ----

struct Fit {
  VectorX predicted;  // sample-major
  VectorX rms_residual;
  double relative_error = 0.0;
};

Fit Evaluate(const VectorX& predicted, const VectorX& measured, int nv) {
  Fit f;
  f.predicted = predicted;
  const VectorX r = measured - predicted;
  f.rms_residual = RmsPerChannel(r, nv);
  f.relative_error = measured.norm() > 0.0 ? r.norm() / measured.norm() : r.norm();
  return f;
}

std::string Csv(double x) { return FormatShortest(x); }

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void WriteTorquePlot(const fs::path& path, const std::string& title, const Processed& d,
                     const VectorX& predicted, const std::vector<std::string>& joints) {
  const int nv = static_cast<int>(joints.size());
  std::vector<PlotPanel> panels;
  // At most ~2000 points per curve keep the picture readable.
  const Eigen::Index n = d.t.size();
  const Eigen::Index step = std::max<Eigen::Index>(1, n / 2000);
  for (int j = 0; j < nv; ++j) {
    PlotPanel panel;
    PlotSeries measured, model;
    measured.label = "measured";
    model.label = "predicted";
    model.style = LineStyle::kDashed;
    measured.line_width = model.line_width = 1.5;
    for (Eigen::Index k = 0; k < n; k += step) {
      measured.x.push_back(d.t[k]);
      model.x.push_back(d.t[k]);
      measured.y.push_back(d.tau(k, j));
      model.y.push_back(predicted[k * nv + j]);
    }
    panel.series = {measured, model};
    panel.options.title = joints[j];
    panel.options.x_label = "t [s]";
    panel.options.y_label = "tau";
    panel.options.width = 600;
    panel.options.height = 300;
    panels.push_back(panel);
  }
  WritePlotGrid(path.string(), panels, nv > 4 ? 2 : 1, title);
}

}  // namespace

int RunIdentify(const IdentifyRequest& request, std::ostream& out) {
  const Model& model = request.model;
  const int nv = model.nv();
  const std::vector<std::string> joints = JointNames(model);
  Processed all = Process(ReadSignals(request.data, model), request, "data");
  Processed train = all, valid;
  bool has_validation = false;
  if (request.validation) {
    valid = Process(ReadSignals(*request.validation, model), request, "validation data");
    has_validation = true;
  } else if (request.validation_fraction > 0.0) {
    const Eigen::Index n = all.t.size();
    const Eigen::Index nval =
        static_cast<Eigen::Index>(std::floor(request.validation_fraction * n));
    if (nval < 1 || n - nval < 3)
      throw Error("validation_fraction: " + std::to_string(request.validation_fraction) + " of " +
                  std::to_string(n) + " samples leaves no validation or training part");
    train = Rows(all, 0, n - nval);
    valid = Rows(all, n - nval, nval);
    has_validation = true;
  }

  const RegressorOptions& options = request.regressor;
  const std::vector<MotorTerm> motor = MotorTerms(request);
  const int p = NumRegressorColumns(model, options) + static_cast<int>(motor.size());
  const BaseParameters base = ModelBaseParameters(model, options, motor);
  const int r = base.rank();
  if (static_cast<Eigen::Index>(train.t.size()) * nv <= r)
    throw Error("data: too short: " + std::to_string(train.t.size()) + " samples of " +
                std::to_string(nv) + " joints for " + std::to_string(r) + " base parameters");
  MatrixX W;
  VectorX tau;
  Stack(model, options, motor, train, &W, &tau);
  const MatrixX Wb = base.BaseRegressor(W);
  const LeastSquaresResult ls =
      SolveLeastSquares(Wb, tau, nv, {.weighted = request.method != IdentifyMethod::kOls});
  // Progress starts once the data are known to be good, so that bad input gives one line.
  Progress(
      kName,
      "model " + request.model_path.string() + " (" + std::to_string(model.num_links()) +
          " links, nv = " + std::to_string(nv) + "): " + std::to_string(train.t.size()) +
          " training samples at " + FormatShortest(train.rate_hz) + " Hz" +
          (has_validation ? ", " + std::to_string(valid.t.size()) + " validation" : std::string()) +
          "; " + std::to_string(r) + " base parameters");
  std::vector<std::string> warnings;
  if (ls.condition_number > request.condition_warning) {
    warnings.push_back("poor excitation: the condition number of the base regressor is " +
                       FormatShortest(ls.condition_number) + " (warning above " +
                       FormatShortest(request.condition_warning) + ")");
    Progress(kName, "warning: " + warnings.back());
  }

  // Physically consistent standard parameters (the identified URDF; the estimate itself for
  // method consistent), on the same per-joint weights as WLS.
  MatrixX Ww = W;
  VectorX tw = tau;
  for (Eigen::Index row = 0; row < Ww.rows(); ++row) {
    const double s = ls.channel_sigma[row % nv];
    const double w = s > 0.0 ? 1.0 / s : 1.0;
    Ww.row(row) *= w;
    tw[row] *= w;
  }
  VectorX prior = VectorX::Zero(p);
  prior.head(p - motor.size()) = StandardParameters(model, options);
  // Three starts, the lowest cost wins: the prior, and the least-squares estimate (dependent
  // parameters at the prior) with its inconsistent links projected or replaced by a 1 kg body.
  ConsistentOptions consistent_options;
  consistent_options.prior_weight = request.prior_weight;
  consistent_options.max_iterations = 100;
  ConsistentResult consistent =
      SolveConsistent(Ww, tw, model.num_links(), prior, consistent_options);
  consistent_options.start = base.ToStandard(ls.beta, prior);
  for (bool project : {true, false}) {
    consistent_options.project_start = project;
    ConsistentResult from_ls =
        SolveConsistent(Ww, tw, model.num_links(), prior, consistent_options);
    if (from_ls.final_cost < consistent.final_cost) consistent = std::move(from_ls);
  }
  Ww.resize(0, 0);

  VectorX beta = ls.beta;
  if (request.method == IdentifyMethod::kConsistent) beta = base.ToBase(consistent.phi);
  const Fit fit = Evaluate(Wb * beta, tau, nv);
  const Fit fit_consistent = Evaluate(W * consistent.phi, tau, nv);
  Fit fit_valid, fit_valid_consistent;
  VectorX tau_valid;
  if (has_validation) {
    MatrixX Wv;
    Stack(model, options, motor, valid, &Wv, &tau_valid);
    fit_valid = Evaluate(base.BaseRegressor(Wv) * beta, tau_valid, nv);
    fit_valid_consistent = Evaluate(Wv * consistent.phi, tau_valid, nv);
  }
  if (!beta.allFinite() || !consistent.phi.allFinite())
    throw std::runtime_error("the estimate has non-finite values");

  const char* method_name = request.method == IdentifyMethod::kOls   ? "ols"
                            : request.method == IdentifyMethod::kWls ? "wls"
                                                                     : "consistent";
  // ---- report ----
  std::ostringstream json_text;
  {
    JsonWriter json(&json_text);
    json.BeginObject();
    json.Member("command", kName);
    json.Member("version", kVersion);
    json.Key("model");
    json.BeginObject();
    json.Member("path", request.model_path.string());
    json.Member("name", model.name());
    json.Member("num_links", model.num_links());
    json.Member("nv", nv);
    json.EndObject();
    json.Key("joints");
    json.BeginArray();
    for (const std::string& j : joints) json.String(j);
    json.EndArray();
    json.Member("method", method_name);
    json.Member("training_samples", static_cast<int>(train.t.size()));
    json.Member("validation_samples", has_validation ? static_cast<int>(valid.t.size()) : 0);
    json.Member("sample_rate_hz", train.rate_hz);
    json.Member("num_standard_parameters", p);
    json.Member("num_base_parameters", r);
    json.Member("condition_number", ls.condition_number);
    json.Member("relative_error", fit.relative_error);
    json.Member("rms_residual_per_joint", fit.rms_residual);
    json.Member("rms_measured_per_joint", ls.rms_measured);
    json.Member("noise_sigma_per_joint", ls.channel_sigma);
    if (has_validation) {
      json.Member("validation_rms_per_joint", fit_valid.rms_residual);
      json.Member("validation_relative_error", fit_valid.relative_error);
      json.Member("validation_rms_measured_per_joint", RmsPerChannel(tau_valid, nv));
    }
    json.Key("consistent");
    json.BeginObject();
    json.Member("relative_error", fit_consistent.relative_error);
    json.Member("rms_residual_per_joint", fit_consistent.rms_residual);
    if (has_validation) json.Member("validation_rms_per_joint", fit_valid_consistent.rms_residual);
    json.Member("iterations", consistent.iterations);
    json.Key("converged");
    json.Bool(consistent.converged);
    json.Member("prior_weight", request.prior_weight);
    json.EndObject();
    json.Key("base_parameters");
    json.BeginArray();
    for (int k = 0; k < r; ++k) {
      json.BeginObject();
      json.Member("expression", base.expressions[k]);
      json.Member("value", beta[k]);
      json.Member("std_dev", ls.std_dev[k]);
      json.Member("relative_std_percent", ls.relative_std_percent[k]);
      json.EndObject();
    }
    json.EndArray();
    json.Key("warnings");
    json.BeginArray();
    for (const std::string& w : warnings) json.String(w);
    json.EndArray();
    json.EndObject();
  }

  // ---- summary on stdout ----
  out << "model " << model.name() << ": nv = " << nv << ", " << p << " standard and " << r
      << " base parameters, method " << method_name << "\n";
  out << "training: " << train.t.size() << " samples; condition number "
      << FormatShortest(ls.condition_number) << "; relative error " << std::setprecision(4)
      << fit.relative_error << "\n";
  out << std::left << std::setw(24) << "joint" << std::right << std::setw(14) << "rms tau"
      << std::setw(14) << "rms residual" << (has_validation ? "  validation rms" : "") << "\n";
  for (int j = 0; j < nv; ++j) {
    out << std::left << std::setw(24) << joints[j] << std::right << std::setw(14)
        << ls.rms_measured[j] << std::setw(14) << fit.rms_residual[j];
    if (has_validation) out << std::setw(16) << fit_valid.rms_residual[j];
    out << "\n";
  }
  out << "\nbase parameters (value, %sigma, combination)\n";
  for (int k = 0; k < r; ++k)
    out << std::setw(4) << k + 1 << std::setw(14) << beta[k] << std::setw(10)
        << ls.relative_std_percent[k] << "  " << base.expressions[k] << "\n";
  out.flush();
  if (!out) throw std::runtime_error("cannot write the report to standard output");

  if (!request.out_dir.empty()) {
    const fs::path dir(request.out_dir);
    std::ostringstream b;
    b << "index,expression,value,std_dev,relative_std_percent\n";
    for (int k = 0; k < r; ++k)
      b << k + 1 << "," << Quote(base.expressions[k]) << "," << Csv(beta[k]) << ","
        << Csv(ls.std_dev[k]) << "," << Csv(ls.relative_std_percent[k]) << "\n";
    WriteFileAtomically(dir / "base_parameters.csv", b.str());
    std::ostringstream s;
    s << "name,value,prior\n";
    for (int c = 0; c < p; ++c)
      s << base.standard_names[c] << "," << Csv(consistent.phi[c]) << "," << Csv(prior[c]) << "\n";
    WriteFileAtomically(dir / "standard_parameters.csv", s.str());
    try {
      WriteUrdf(ModelWithParameters(model, consistent.phi), (dir / "identified.urdf").string());
    } catch (const Error& e) {
      throw std::runtime_error(std::string("identified.urdf: ") + e.what());
    }
    WriteFileAtomically(dir / "report.json", json_text.str());
    try {
      WriteTorquePlot(dir / "torques.png", "training: measured and predicted torques", train,
                      fit.predicted, joints);
      if (has_validation)
        WriteTorquePlot(dir / "validation_torques.png",
                        "validation: measured and predicted torques", valid, fit_valid.predicted,
                        joints);
    } catch (const Error& e) {
      throw std::runtime_error(e.what());
    }
    Progress(kName, "wrote " + dir.string() +
                        "/{base_parameters.csv, standard_parameters.csv, identified.urdf, "
                        "report.json, torques.png" +
                        (has_validation ? std::string(", validation_torques.png}") : "}"));
  }
  return kExitSuccess;
}

// ---- configuration ----

namespace {

struct IdentifyArgs {
  CommonOptions common;
  std::string method;
  CLI::Option* method_option = nullptr;
};

IdentifyMethod ParseMethod(const std::string& text, const std::string& what) {
  if (text == "ols") return IdentifyMethod::kOls;
  if (text == "wls") return IdentifyMethod::kWls;
  if (text == "consistent") return IdentifyMethod::kConsistent;
  throw Error(what + ": '" + text + "' is not one of ols, wls, consistent");
}

/// Reads values of the config with file:line:key context.
class Reader {
 public:
  Reader(const ConfigFile& config, fs::path root) : config_(config), root_(std::move(root)) {}

  std::string Where(const YAML::Node& node, const std::string& key) const {
    return config_.Where(node, key);
  }
  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) throw Error(Where(node, key) + ": expected a single value");
    return node.Scalar();
  }
  double Number(const YAML::Node& node, const std::string& key) const {
    return ParseNumber(String(node, key), Where(node, key));
  }
  int Integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
    const double x = Number(node, key);
    if (x != std::floor(x) || x < lo || x > hi)
      throw Error(Where(node, key) + ": expected an integer in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "], got " + String(node, key));
    return static_cast<int>(x);
  }
  bool Bool(const YAML::Node& node, const std::string& key) const {
    const std::string s = String(node, key);
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    throw Error(Where(node, key) + ": expected true or false, got '" + s + "'");
  }
  VectorX Numbers(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) throw Error(Where(node, key) + ": expected a list of numbers");
    VectorX v(static_cast<Eigen::Index>(node.size()));
    for (std::size_t i = 0; i < node.size(); ++i)
      v[static_cast<Eigen::Index>(i)] = Number(node[i], key + "[" + std::to_string(i) + "]");
    return v;
  }
  /// A path relative to the project root; "../shared/..." is taken from $MOTID_SHARED when set.
  fs::path Path(const YAML::Node& node, const std::string& key) const {
    const std::string text = String(node, key);
    const fs::path path = ResolveConfigPath(text, root_);
    if (!fs::exists(path)) throw Error(Where(node, key) + ": no such file " + path.string());
    return path;
  }
  const ConfigFile& config() const { return config_; }

 private:
  const ConfigFile& config_;
  fs::path root_;
};

IdentifyData ReadDataSection(const Reader& in, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) throw Error(in.Where(node, key) + ": expected a mapping");
  in.config().CheckKeys(node, key, {"layout", "file", "q", "qd", "tau", "time", "rate"});
  IdentifyData d;
  const std::string layout = node["layout"] ? in.String(node["layout"], key + ".layout") : "csv";
  if (layout == "csv") {
    d.layout = IdentifyData::Layout::kCsv;
  } else if (layout == "tables") {
    d.layout = IdentifyData::Layout::kTables;
  } else if (layout == "stacked") {
    d.layout = IdentifyData::Layout::kStacked;
  } else {
    throw Error(in.Where(node["layout"], key + ".layout") + ": '" + layout +
                "' is not one of csv, tables, stacked");
  }
  if (d.layout == IdentifyData::Layout::kCsv) {
    if (!node["file"]) throw Error(in.Where(node, key) + ": layout csv needs 'file'");
    d.csv = in.Path(node["file"], key + ".file");
    return d;
  }
  for (const char* need : {"q", "tau"})
    if (!node[need])
      throw Error(in.Where(node, key) + ": layout " + layout + " needs '" + need + "'");
  d.q = in.Path(node["q"], key + ".q");
  d.tau = in.Path(node["tau"], key + ".tau");
  if (node["qd"]) d.qd = in.Path(node["qd"], key + ".qd");
  if (node["time"]) d.time = in.Path(node["time"], key + ".time");
  if (node["rate"]) {
    d.rate_hz = in.Number(node["rate"], key + ".rate");
    if (!(d.rate_hz > 0.0)) throw Error(in.Where(node["rate"], key + ".rate") + ": must be > 0");
  }
  if (d.time.empty() && d.rate_hz <= 0.0)
    throw Error(in.Where(node, key) + ": give 'time' (a file) or 'rate' (Hz)");
  return d;
}

Model ReadModel(const fs::path& path, bool inertials, const std::string& what) {
  UrdfOptions options;
  options.read_geometry = false;
  try {
    if (inertials) return ReadUrdf(path.string(), options);
    // Without <inertial> elements every link reads as massless; the identification needs only
    // the kinematics.
    std::string xml = ReadText(path, "URDF");
    for (std::size_t a; (a = xml.find("<inertial")) != std::string::npos;) {
      const std::size_t b = xml.find("</inertial>", a);
      if (b == std::string::npos) break;
      xml.erase(a, b + 11 - a);
    }
    return ParseUrdf(xml, path.string(), options);
  } catch (const Error& e) {
    throw Error(what + ": " + e.what());
  }
}

IdentifyRequest ResolveRequest(const IdentifyArgs& args) {
  if (args.common.config_path.empty())
    throw Error("CONFIG: motid identify needs a config file (see 'motid identify --help')");
  const ConfigFile config = ConfigFile::Load(args.common.config_path);
  const YAML::Node& root = config.root();
  config.CheckKeys(
      root, "",
      {"project_root", "model", "urdf_inertials", "data", "validation", "validation_fraction",
       "transmission", "processing", "parameters", "method", "prior_weight", "condition_warning"});
  fs::path base_dir = fs::absolute(args.common.config_path).parent_path();
  if (const YAML::Node pr = root["project_root"]) {
    if (!pr.IsScalar())
      throw Error(config.Where(pr, "project_root") + ": expected a folder, relative to the config");
    base_dir = (base_dir / pr.Scalar()).lexically_normal();
  }
  const Reader in(config, base_dir);

  IdentifyRequest request;
  request.config_path = args.common.config_path;
  if (!root["model"]) throw Error(config.path() + ": no 'model' (a URDF file)");
  request.model_path = in.Path(root["model"], "model");
  if (root["urdf_inertials"]) {
    const std::string v = in.String(root["urdf_inertials"], "urdf_inertials");
    if (v != "read" && v != "ignore")
      throw Error(in.Where(root["urdf_inertials"], "urdf_inertials") + ": '" + v +
                  "' is not one of read, ignore");
    request.read_urdf_inertials = v == "read";
  }
  request.model =
      ReadModel(request.model_path, request.read_urdf_inertials, in.Where(root["model"], "model"));
  const int nv = request.model.nv();
  if (nv == 0) throw Error(in.Where(root["model"], "model") + ": the model has no joints");

  if (!root["data"]) throw Error(config.path() + ": no 'data' section");
  request.data = ReadDataSection(in, root["data"], "data");
  if (root["validation"])
    request.validation = ReadDataSection(in, root["validation"], "validation");
  if (root["validation_fraction"]) {
    request.validation_fraction = in.Number(root["validation_fraction"], "validation_fraction");
    if (!(request.validation_fraction >= 0.0 && request.validation_fraction < 1.0))
      throw Error(in.Where(root["validation_fraction"], "validation_fraction") +
                  ": must lie in [0, 1)");
  }

  if (const YAML::Node t = root["transmission"]) {
    config.CheckKeys(t, "transmission",
                     {"gear_ratios", "couplings", "position_offsets", "motor_terms"});
    IdentifyTransmission& tr = request.transmission;
    tr.enabled = true;
    tr.R = MatrixX::Identity(nv, nv);
    tr.offsets = VectorX::Zero(nv);
    if (t["gear_ratios"]) {
      const VectorX g = in.Numbers(t["gear_ratios"], "transmission.gear_ratios");
      CheckSize(g, nv, in.Where(t["gear_ratios"], "transmission.gear_ratios"), "nv of the model");
      tr.R.diagonal() = g;
    }
    if (const YAML::Node c = t["couplings"]) {
      if (!c.IsSequence())
        throw Error(in.Where(c, "transmission.couplings") +
                    ": expected a list of [row, column, value]");
      for (std::size_t i = 0; i < c.size(); ++i) {
        const std::string key = "transmission.couplings[" + std::to_string(i) + "]";
        const VectorX e = in.Numbers(c[i], key);
        if (e.size() != 3 || e[0] != std::floor(e[0]) || e[1] != std::floor(e[1]) || e[0] < 1 ||
            e[1] < 1 || e[0] > nv || e[1] > nv)
          throw Error(in.Where(c[i], key) +
                      ": expected [row, column, value] with row and column in 1.." +
                      std::to_string(nv));
        tr.R(static_cast<int>(e[0]) - 1, static_cast<int>(e[1]) - 1) = e[2];
      }
    }
    if (t["position_offsets"]) {
      tr.offsets = in.Numbers(t["position_offsets"], "transmission.position_offsets");
      CheckSize(tr.offsets, nv, in.Where(t["position_offsets"], "transmission.position_offsets"),
                "nv of the model");
    }
    if (t["motor_terms"]) tr.motor_terms = in.Bool(t["motor_terms"], "transmission.motor_terms");
    if (!(std::abs(tr.R.determinant()) > 1e-12))
      throw Error(in.Where(t, "transmission") + ": the motor-to-joint matrix is singular");
  }

  if (const YAML::Node pr = root["processing"]) {
    config.CheckKeys(pr, "processing",
                     {"resample_hz", "time_range", "lowpass_hz", "filter_torques", "filter_order",
                      "trim", "decimate"});
    IdentifyProcessing& p = request.processing;
    if (pr["resample_hz"]) p.resample_hz = in.Number(pr["resample_hz"], "processing.resample_hz");
    if (pr["time_range"]) {
      const VectorX r = in.Numbers(pr["time_range"], "processing.time_range");
      if (r.size() != 2 || !(r[1] > r[0]))
        throw Error(in.Where(pr["time_range"], "processing.time_range") +
                    ": expected [begin, end] with end > begin");
      p.time_begin = r[0];
      p.time_end = r[1];
    }
    if (pr["lowpass_hz"]) p.lowpass_hz = in.Number(pr["lowpass_hz"], "processing.lowpass_hz");
    if (pr["filter_torques"])
      p.filter_torques = in.Bool(pr["filter_torques"], "processing.filter_torques");
    if (pr["filter_order"])
      p.filter_order = in.Integer(pr["filter_order"], "processing.filter_order", 1, 20);
    if (pr["trim"]) p.trim = in.Integer(pr["trim"], "processing.trim", 0, 1000000);
    if (pr["decimate"]) p.decimate = in.Integer(pr["decimate"], "processing.decimate", 1, 100000);
  }

  if (const YAML::Node pa = root["parameters"]) {
    config.CheckKeys(pa, "parameters", {"friction", "rotor_inertia", "coulomb_velocity"});
    RegressorOptions& o = request.regressor;
    if (const YAML::Node f = pa["friction"]) {
      if (!f.IsSequence())
        throw Error(in.Where(f, "parameters.friction") +
                    ": expected a list of viscous, coulomb, offset");
      for (std::size_t i = 0; i < f.size(); ++i) {
        const std::string key = "parameters.friction[" + std::to_string(i) + "]";
        const std::string v = in.String(f[i], key);
        if (v == "viscous") {
          o.viscous_friction = true;
        } else if (v == "coulomb") {
          o.coulomb_friction = true;
        } else if (v == "offset") {
          o.friction_offset = true;
        } else {
          throw Error(in.Where(f[i], key) + ": '" + v + "' is not one of viscous, coulomb, offset");
        }
      }
    }
    if (pa["rotor_inertia"])
      o.rotor_inertia = in.Bool(pa["rotor_inertia"], "parameters.rotor_inertia");
    if (pa["coulomb_velocity"]) {
      o.coulomb_velocity = in.Number(pa["coulomb_velocity"], "parameters.coulomb_velocity");
      if (!(o.coulomb_velocity > 0.0))
        throw Error(in.Where(pa["coulomb_velocity"], "parameters.coulomb_velocity") +
                    ": must be > 0");
    }
  }
  if (*args.method_option) {
    request.method = ParseMethod(args.method, "--method");
  } else if (root["method"]) {
    request.method =
        ParseMethod(in.String(root["method"], "method"), in.Where(root["method"], "method"));
  }
  if (root["prior_weight"]) {
    request.prior_weight = in.Number(root["prior_weight"], "prior_weight");
    if (!(request.prior_weight >= 0.0))
      throw Error(in.Where(root["prior_weight"], "prior_weight") + ": must be >= 0");
  }
  if (root["condition_warning"])
    request.condition_warning = in.Number(root["condition_warning"], "condition_warning");

  request.out_dir = args.common.out_dir;
  if (!request.out_dir.empty()) PrepareOutputDirectory(request.out_dir, "--out");
  return request;
}

}  // namespace

SubcommandAction AddIdentifyCommand(CLI::App* command) {
  auto args = std::make_shared<IdentifyArgs>();
  AddCommonOptions(command, &args->common);
  args->method_option =
      command
          ->add_option("--method", args->method,
                       "ols, wls (default) or consistent (overrides the config's 'method')")
          ->type_name("METHOD");
  command->footer(
      "The config names the URDF, the data files and the processing; docs/identification.md "
      "describes every key. With --out DIR: base_parameters.csv, standard_parameters.csv, "
      "identified.urdf, report.json, torques.png (and validation_torques.png).");
  return [args] { return RunIdentify(ResolveRequest(*args), std::cout); };
}

}  // namespace motid::app
