// Segment inertial parameters of a measured trial from its base-link dynamics
// (segment_identification.h), with a held-out check: parameters fitted on the first part of the
// trial are judged by the root residuals of the rest, against the model's own (scaled generic)
// parameters (docs/dynamics.md, "Segment parameters").
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/core/json_writer.h"
#include "motid/dynamics/residual_reduction.h"
#include "motid/ident/segment_identification.h"
#include "motid/model/model.h"

namespace motid {

struct TrialSegmentsOptions {
  /// The first fit_fraction of the frames fits, the rest is held out; in (0, 1).
  double fit_fraction = 0.5;
  /// body_mass 0: the model's total mass (the scaled model carries the measured mass).
  SegmentIdentificationOptions identification;
  /// Adds every pair of links named <x>_r and <x>_l (OpenSim's convention) to the symmetric
  /// pairs, mirrored about their frames' z axis.
  bool symmetric_sides = false;
  /// Whether a residual reduction that follows uses the parameters identified on all frames
  /// (false: the model's own; the held-out table is then only a report).
  bool apply = true;

  bool IsValid(std::string* error) const;
};

/// RMS per world axis of the root residual force [N] and moment [N m] over some frames.
struct ResidualRms {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
};

struct TrialSegmentsReport {
  int fit_frames = 0, held_out_frames = 0;
  ResidualRms fit_generic, fit_identified;            ///< on the fitted frames
  ResidualRms held_out_generic, held_out_identified;  ///< on the held-out frames
  /// Identified on all frames: the parameters and the model that carries them.
  VectorX phi_generic, phi;
  Model model;
  SegmentIdentificationResult all;  ///< the identification on all frames
  double body_mass = 0.0;           ///< [kg] used
  bool applied = false;             ///< TrialSegmentsOptions::apply
};

/// Root residuals of `frames` of `input` with `model`'s parameters.
ResidualRms RootResidualRms(const Model& model, const ResidualReductionInput& input, int first,
                            int count);

/// Writes, inside an open object, "segment_parameters": the held-out table (RMS per axis with
/// the generic and the identified parameters on the fitted and the held-out frames) and, per
/// segment, the masses and centres of mass before and after, with their identifiability.
void WriteTrialSegmentsSummary(const TrialSegmentsReport& report, JsonWriter* j);

/// Identifies the segments on the first part, checks them on the rest, then identifies on all
/// frames. @throws motid::Error on bad options or too few frames in either part.
TrialSegmentsReport IdentifyTrialSegments(const Model& model, const ResidualReductionInput& input,
                                          const TrialSegmentsOptions& options = {});

}  // namespace motid
