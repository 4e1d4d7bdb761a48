// Identification from logged runs, end to end: processing of the logs (transmission, resampling,
// low-pass filter, differentiation), the regressor stacked over the samples with the terms of
// motors that drive several joints, base parameters, least squares and the physically consistent
// estimate, and the fit on training and validation data (docs/identification.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motid/ident/base_parameters.h"
#include "motid/ident/consistent.h"
#include "motid/ident/estimation.h"
#include "motid/ident/regressor.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// Samples of one logged run, one row per sample (n x nv), as logged (motor side when the
/// transmission is enabled).
struct JointLogs {
  VectorX t;           ///< n sample times [s]
  MatrixX q, qd, tau;  ///< qd may be empty (then differentiated from q)
};

/// Motor-side logs: q_motor = R q (plus offsets removed), tau = R^T tau_motor.
struct IdentifyTransmission {
  bool enabled = false;
  MatrixX R;        ///< nv x nv
  VectorX offsets;  ///< added to the joint positions after the conversion
  /// Friction and rotor-inertia columns of every motor that drives more than one joint (a row of
  /// R with several entries), in that motor's velocity u = (R qd)_k / R_kk, acting on the joints
  /// through (R^T)_k / R_kk.
  bool motor_terms = false;
};

struct IdentifyProcessing {
  double resample_hz = 0.0;  ///< 0: resample only irregular times (at their mean rate)
  std::optional<double> time_begin, time_end;
  double lowpass_hz = 0.0;     ///< 0: no filter
  bool filter_torques = true;  ///< also low-pass the torques (else only q and qd)
  int filter_order = 4;
  int trim = 0;  ///< samples dropped at each end after differentiation
  int decimate = 1;
};

enum class IdentifyMethod { kOls, kWls, kConsistent };

/// "ols", "wls", "consistent".
const char* IdentifyMethodName(IdentifyMethod method);

struct IdentifyFromLogsOptions {
  IdentifyTransmission transmission;
  IdentifyProcessing processing;
  RegressorOptions regressor;
  IdentifyMethod method = IdentifyMethod::kWls;
  double prior_weight = 1e-6;         ///< of the physically consistent estimate
  double condition_warning = 1000.0;  ///< warn above this condition number
  /// Held-out tail of the run when no validation run is given (0: none).
  double validation_fraction = 0.0;
  /// Called with progress lines (the sizes once the data are known good, warnings); may be empty.
  std::function<void(const std::string&)> progress;

  /// False with a reason in `error` if an option is out of range.
  bool IsValid(std::string* error) const;
};

/// The logs after processing, joint side, one row per sample.
struct ProcessedLogs {
  VectorX t;
  MatrixX q, qd, qdd, tau;
  double rate_hz = 0.0;
  int raw_samples = 0;
};

struct IdentificationFit {
  VectorX predicted;  ///< sample-major, n * nv
  VectorX rms_residual;
  double relative_error = 0.0;
};

struct IdentifyFromLogsResult {
  ProcessedLogs train, validation;
  bool has_validation = false;
  int num_standard_parameters = 0;  ///< of the model and the motor terms
  BaseParameters base;
  LeastSquaresResult least_squares;
  ConsistentResult consistent;  ///< standard parameters phi (the identified model)
  VectorX prior;                ///< the model's standard parameters (0 for the motor terms)
  VectorX beta;                 ///< base parameters by the chosen method
  IdentificationFit fit, fit_consistent;                        ///< on the training data
  IdentificationFit validation_fit, validation_fit_consistent;  ///< when has_validation
  VectorX validation_tau;  ///< measured validation torques, sample-major
  std::vector<std::string> warnings;
};

/// Processes one run (transmission, time range, resampling, filter, differentiation, trim,
/// decimation). Throws motid::Error prefixed with `what` for too short or non-increasing data.
ProcessedLogs ProcessLogs(JointLogs logs, const IdentifyTransmission& transmission,
                          const IdentifyProcessing& processing, const std::string& what);

/// Identifies the parameters of `model` from `data` (validated on `validation`, or on the tail of
/// `data` given by options.validation_fraction). Throws motid::Error on bad input (too short,
/// invalid options) and ComputationError when the estimate is not finite.
IdentifyFromLogsResult IdentifyFromLogs(const Model& model, const JointLogs& data,
                                        const std::optional<JointLogs>& validation,
                                        const IdentifyFromLogsOptions& options);

}  // namespace motid
