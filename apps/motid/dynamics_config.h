// The keys of `motid dynamics` (docs/apps.md): a YAML config, or OpenSim's
// *_Setup_InverseDynamics.xml read as it is.
#pragma once

#include <string>

#include "config.h"
#include "motid/dynamics/run_dynamics.h"

namespace motid::app {

/// What `motid dynamics` runs and writes.
struct DynamicsConfig {
  DynamicsRequest request;
  std::string source;  ///< the config or setup file, for the summary
  int plot_columns = 4;
};

/// Reads a YAML config:
///   model: subject.osim            # .osim or .urdf (relative to the config's project root)
///   coordinates: walk_ik.mot       # .mot/.sto/.csv; degrees or radians as the file says
///   coordinates_in_degrees: yes    # only when the file does not say
///   time: [0.5, 1.6]               # optional time range [s]
///   lowpass_hz: 6                  # coordinate low-pass cut-off; negative: none (default 6)
///   external_loads: walk_grf.xml   # OpenSim ExternalLoads file, or:
///   force_plates:                  # the plates of a C3D file
///     file: trial.c3d
///     bodies: [auto, auto]         # per plate: a body, auto or none (default: all auto)
///     feet: [calcn_r, calcn_l]     # candidates of auto (default)
///     threshold_n: 20              # below it a plate carries no load
///   reduce_residuals:              # optional: correct the coordinates (residual_reduction.h)
///     knot_spacing_s: 0.05         # B-spline correction; degree: 3
///     force_scale_n: 1             # residual weights: 1 N weighs as much as ...
///     moment_scale_nm: 1
///     angle_scale_deg: 0.5         # ... this coordinate change (translation_scale_m: 0.005)
///     max_angle_change_deg: 10     # bounds (max_translation_change_m: 0.05)
///     max_iterations: 50
///   segment_parameters:            # optional: identify segments from the root rows first
///     fit_fraction: 0.5            # first part fits, the rest is held out (validation table)
///     prior_weight: 0.001          # of the model's own parameters
///     body_mass_kg: 72.6           # default: the model's total mass
///     symmetric_sides: no          # tie <x>_r and <x>_l
///     apply: yes                   # the reduction uses them (no: report only)
DynamicsConfig ReadDynamicsConfig(const Config& config);

/// The same from an OpenSim inverse-dynamics setup file (paths relative to it).
DynamicsConfig ReadDynamicsSetup(const std::string& path);

/// Either of the two by the file's extension: .xml a setup file, else a YAML config.
DynamicsConfig ReadDynamicsFile(const std::string& path);

}  // namespace motid::app
