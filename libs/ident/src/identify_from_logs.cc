#include "motid/ident/identify_from_logs.h"

#include <Eigen/LU>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include "motid/core/error.h"
#include "motid/core/format.h"
#include "motid/ident/signal.h"

namespace motid {
namespace {

// Shortest decimal text that reads back as `x`, for messages.
std::string ShortNumber(double x) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

ProcessedLogs Process(JointLogs s, const IdentifyTransmission& transmission,
                      const IdentifyProcessing& p, const std::string& what) {
  ProcessedLogs out;
  out.raw_samples = static_cast<int>(s.t.size());
  if (s.t.size() < 3) throw Error(what + ": too short: " + std::to_string(s.t.size()) + " samples");
  for (Eigen::Index i = 1; i < s.t.size(); ++i)
    if (!(s.t[i] > s.t[i - 1]))
      throw Error(what + ": time does not increase at sample " + std::to_string(i + 1) + " (" +
                  std::to_string(s.t[i]) + " s after " + std::to_string(s.t[i - 1]) + " s)");
  if (transmission.enabled) {
    // Rows are samples: q = R^-1 q_motor, tau = R^T tau_motor.
    const MatrixX Rinv = transmission.R.inverse();
    s.q = s.q * Rinv.transpose();
    s.q.rowwise() += transmission.offsets.transpose();
    if (s.qd.size() > 0) s.qd = s.qd * Rinv.transpose();
    s.tau = s.tau * transmission.R;
  }
  // Irregular or requested rate: linear resampling onto a uniform grid.
  const Eigen::Index n0 = s.t.size();
  const VectorX dt = s.t.tail(n0 - 1) - s.t.head(n0 - 1);
  const double mean_dt = (s.t[n0 - 1] - s.t[0]) / static_cast<double>(n0 - 1);
  if (p.resample_hz > 0.0 || dt.maxCoeff() > 1.01 * dt.minCoeff()) {
    const double rate = p.resample_hz > 0.0 ? p.resample_hz : 1.0 / mean_dt;
    // A rate far beyond the data's would allocate gigabytes: bounded before anything is built.
    constexpr double kMaxSamples = 1e7;
    const double samples = (s.t[n0 - 1] - s.t[0]) * rate + 1.0;
    if (!(samples <= kMaxSamples))
      throw Error(what + ": resampling " + FormatShortest(s.t[n0 - 1] - s.t[0]) + " s at " +
                  FormatShortest(rate) + " Hz (processing.resample_hz) gives " +
                  FormatShortest(samples) + " samples, more than the bound of " +
                  FormatShortest(kMaxSamples));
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

ProcessedLogs Rows(const ProcessedLogs& p, Eigen::Index begin, Eigen::Index count) {
  ProcessedLogs out;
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

std::vector<MotorTerm> MotorTerms(const IdentifyTransmission& tr, const RegressorOptions& o) {
  std::vector<MotorTerm> terms;
  if (!tr.enabled || !tr.motor_terms) return terms;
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
           const ProcessedLogs& d, MatrixX* W, VectorX* tau) {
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

IdentificationFit Evaluate(const VectorX& predicted, const VectorX& measured, int nv) {
  IdentificationFit f;
  f.predicted = predicted;
  const VectorX r = measured - predicted;
  f.rms_residual = RmsPerChannel(r, nv);
  f.relative_error = measured.norm() > 0.0 ? r.norm() / measured.norm() : r.norm();
  return f;
}

}  // namespace

const char* IdentifyMethodName(IdentifyMethod method) {
  switch (method) {
    case IdentifyMethod::kOls:
      return "ols";
    case IdentifyMethod::kWls:
      return "wls";
    case IdentifyMethod::kConsistent:
      return "consistent";
  }
  return "?";
}

bool IdentifyFromLogsOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const IdentifyProcessing& p = processing;
  if (!(p.resample_hz >= 0.0)) return fail("processing.resample_hz must be >= 0");
  if (!(p.lowpass_hz >= 0.0)) return fail("processing.lowpass_hz must be >= 0");
  if (p.filter_order < 1) return fail("processing.filter_order must be >= 1");
  if (p.trim < 0) return fail("processing.trim must be >= 0");
  if (p.decimate < 1) return fail("processing.decimate must be >= 1");
  if (!(validation_fraction >= 0.0 && validation_fraction < 1.0))
    return fail("validation_fraction must be in [0, 1)");
  if (!(prior_weight >= 0.0)) return fail("prior_weight must be >= 0");
  if (transmission.enabled && (transmission.R.rows() != transmission.R.cols() ||
                               transmission.R.rows() != transmission.offsets.size()))
    return fail("transmission: R must be square with one offset per row");
  return true;
}

ProcessedLogs ProcessLogs(JointLogs logs, const IdentifyTransmission& transmission,
                          const IdentifyProcessing& processing, const std::string& what) {
  return Process(std::move(logs), transmission, processing, what);
}

IdentifyFromLogsResult IdentifyFromLogs(const Model& model, const JointLogs& data,
                                        const std::optional<JointLogs>& validation,
                                        const IdentifyFromLogsOptions& options) {
  std::string invalid;
  if (!options.IsValid(&invalid)) throw Error(invalid);
  const auto progress = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  const int nv = model.nv();
  IdentifyFromLogsResult out;
  ProcessedLogs all = Process(data, options.transmission, options.processing, "data");
  out.train = all;
  if (validation) {
    out.validation =
        Process(*validation, options.transmission, options.processing, "validation data");
    out.has_validation = true;
  } else if (options.validation_fraction > 0.0) {
    const Eigen::Index n = all.t.size();
    const Eigen::Index nval =
        static_cast<Eigen::Index>(std::floor(options.validation_fraction * n));
    if (nval < 1 || n - nval < 3)
      throw Error("validation_fraction: " + std::to_string(options.validation_fraction) + " of " +
                  std::to_string(n) + " samples leaves no validation or training part");
    out.train = Rows(all, 0, n - nval);
    out.validation = Rows(all, n - nval, nval);
    out.has_validation = true;
  }
  const ProcessedLogs& train = out.train;

  const RegressorOptions& regressor = options.regressor;
  const std::vector<MotorTerm> motor = MotorTerms(options.transmission, regressor);
  const int p = NumRegressorColumns(model, regressor) + static_cast<int>(motor.size());
  out.num_standard_parameters = p;
  out.base = ModelBaseParameters(model, regressor, motor);
  const BaseParameters& base = out.base;
  const int r = base.rank();
  if (static_cast<Eigen::Index>(train.t.size()) * nv <= r)
    throw Error("data: too short: " + std::to_string(train.t.size()) + " samples of " +
                std::to_string(nv) + " joints for " + std::to_string(r) + " base parameters");
  MatrixX W;
  VectorX tau;
  Stack(model, regressor, motor, train, &W, &tau);
  const MatrixX Wb = base.BaseRegressor(W);
  out.least_squares =
      SolveLeastSquares(Wb, tau, nv, {.weighted = options.method != IdentifyMethod::kOls});
  const LeastSquaresResult& ls = out.least_squares;
  // Progress starts once the data are known to be good, so that bad input gives one line.
  progress(std::to_string(train.t.size()) + " training samples at " + ShortNumber(train.rate_hz) +
           " Hz" +
           (out.has_validation ? ", " + std::to_string(out.validation.t.size()) + " validation"
                               : std::string()) +
           "; " + std::to_string(r) + " base parameters");
  if (ls.condition_number > options.condition_warning) {
    out.warnings.push_back("poor excitation: the condition number of the base regressor is " +
                           ShortNumber(ls.condition_number) + " (warning above " +
                           ShortNumber(options.condition_warning) + ")");
    progress("warning: " + out.warnings.back());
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
  out.prior = VectorX::Zero(p);
  out.prior.head(p - motor.size()) = StandardParameters(model, regressor);
  // Three starts, the lowest cost wins: the prior, and the least-squares estimate (dependent
  // parameters at the prior) with its inconsistent links projected or replaced by a 1 kg body.
  ConsistentOptions consistent_options;
  consistent_options.prior_weight = options.prior_weight;
  consistent_options.max_iterations = 100;
  out.consistent = SolveConsistent(Ww, tw, model.num_links(), out.prior, consistent_options);
  consistent_options.start = base.ToStandard(ls.beta, out.prior);
  for (bool project : {true, false}) {
    consistent_options.project_start = project;
    ConsistentResult from_ls =
        SolveConsistent(Ww, tw, model.num_links(), out.prior, consistent_options);
    if (from_ls.final_cost < out.consistent.final_cost) out.consistent = std::move(from_ls);
  }
  Ww.resize(0, 0);
  const VectorX& phi = out.consistent.phi;

  out.beta = ls.beta;
  if (options.method == IdentifyMethod::kConsistent) out.beta = base.ToBase(phi);
  out.fit = Evaluate(Wb * out.beta, tau, nv);
  out.fit_consistent = Evaluate(W * phi, tau, nv);
  if (out.has_validation) {
    MatrixX Wv;
    Stack(model, regressor, motor, out.validation, &Wv, &out.validation_tau);
    out.validation_fit = Evaluate(base.BaseRegressor(Wv) * out.beta, out.validation_tau, nv);
    out.validation_fit_consistent = Evaluate(Wv * phi, out.validation_tau, nv);
  }
  if (!out.beta.allFinite() || !phi.allFinite())
    throw ComputationError("the estimate has non-finite values");
  return out;
}

}  // namespace motid
