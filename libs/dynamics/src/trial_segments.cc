#include "motid/dynamics/trial_segments.h"

#include <cmath>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/core/error.h"
#include "motid/ident/regressor.h"

namespace motid {
namespace {

std::vector<SegmentFrame> Frames(const ResidualReductionInput& in, int first, int count) {
  std::vector<SegmentFrame> frames(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    SegmentFrame& f = frames[static_cast<std::size_t>(k)];
    f.q = in.q.row(first + k).transpose();
    f.qd = in.qd.row(first + k).transpose();
    f.qdd = in.qdd.row(first + k).transpose();
    f.loads = in.loads[static_cast<std::size_t>(first + k)];
  }
  return frames;
}

void Rms(const char* key, const ResidualRms& r, JsonWriter* j) {
  j->Key(key);
  j->BeginObject();
  j->Member("residual_force_rms_n", Eigen::VectorXd(r.force));
  j->Member("residual_moment_rms_nm", Eigen::VectorXd(r.moment));
  j->EndObject();
}

}  // namespace

void WriteTrialSegmentsSummary(const TrialSegmentsReport& r, JsonWriter* j) {
  j->Key("segment_parameters");
  j->BeginObject();
  j->Member("body_mass_kg", r.body_mass);
  j->Member("fit_frames", r.fit_frames);
  j->Member("held_out_frames", r.held_out_frames);
  j->Key("applied");
  j->Bool(r.applied);
  j->Key("validation");
  j->BeginObject();
  Rms("fit_generic", r.fit_generic, j);
  Rms("fit_identified", r.fit_identified, j);
  Rms("held_out_generic", r.held_out_generic, j);
  Rms("held_out_identified", r.held_out_identified, j);
  j->EndObject();
  j->Member("base_parameters", r.all.base.rank());
  j->Member("standard_parameters", r.all.base.num_standard());
  j->Member("condition_number", r.all.condition_number);
  j->Key("converged");
  j->Bool(r.all.converged);
  const VectorX m0 = SegmentMasses(r.phi_generic), m = SegmentMasses(r.phi);
  const Eigen::MatrixX3d c0 = SegmentCentresOfMass(r.phi_generic), c = SegmentCentresOfMass(r.phi);
  j->Key("segments");
  j->BeginArray();
  for (int i = 0; i < r.model.num_links(); ++i) {
    j->BeginObject();
    j->Member("link", r.model.link(i).name);
    j->Member("mass_generic_kg", m0[i]);
    j->Member("mass_kg", m[i]);
    j->Member("com_generic_m", Eigen::VectorXd(c0.row(i).transpose()));
    j->Member("com_m", Eigen::VectorXd(c.row(i).transpose()));
    j->Key("mass_identifiable");
    j->Bool(r.all.identifiable[static_cast<std::size_t>(10 * i)]);
    j->EndObject();
  }
  j->EndArray();
  j->EndObject();
}

bool TrialSegmentsOptions::IsValid(std::string* error) const {
  if (!(fit_fraction > 0.0 && fit_fraction < 1.0)) {
    if (error) *error = "fit_fraction must be in (0, 1)";
    return false;
  }
  return identification.IsValid(error);
}

ResidualRms RootResidualRms(const Model& model, const ResidualReductionInput& in, int first,
                            int count) {
  ResidualRms out;
  Data d(model);
  for (int k = first; k < first + count; ++k) {
    ComputeInverseDynamics(model, in.q.row(k).transpose(), in.qd.row(k).transpose(),
                           in.qdd.row(k).transpose(), in.loads[static_cast<std::size_t>(k)], &d);
    out.force.array() += (d.pose[0].R * d.f_joint[0].head<3>()).array().square();
    out.moment.array() += (d.pose[0].R * d.f_joint[0].tail<3>()).array().square();
  }
  out.force = (out.force / std::max(count, 1)).cwiseSqrt();
  out.moment = (out.moment / std::max(count, 1)).cwiseSqrt();
  return out;
}

TrialSegmentsReport IdentifyTrialSegments(const Model& model, const ResidualReductionInput& in,
                                          const TrialSegmentsOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("segment_parameters: " + why);
  const int T = static_cast<int>(in.time.size());
  if (in.q.rows() != T || in.qd.rows() != T || in.qdd.rows() != T ||
      static_cast<int>(in.loads.size()) != T)
    throw Error("segment_parameters: the trial's sizes do not match");
  TrialSegmentsReport r;
  r.fit_frames = static_cast<int>(std::lround(options.fit_fraction * T));
  r.held_out_frames = T - r.fit_frames;
  if (r.fit_frames < 10 || r.held_out_frames < 10)
    throw Error("segment_parameters: " + std::to_string(T) +
                " frames do not give 10 frames to both the fitted and the held-out part");
  r.phi_generic = StandardParameters(model, RegressorOptions{});
  SegmentIdentificationOptions io = options.identification;
  if (io.body_mass == 0.0) io.body_mass = SegmentMasses(r.phi_generic).sum();
  if (options.symmetric_sides) {
    io.mirror_axis = 2;
    for (int i = 0; i < model.num_links(); ++i) {
      const std::string& name = model.link(i).name;
      if (name.size() < 3 || name.compare(name.size() - 2, 2, "_r") != 0) continue;
      const std::string left = name.substr(0, name.size() - 2) + "_l";
      if (model.FindLink(left) >= 0) io.symmetric_pairs.emplace_back(left, name);
    }
  }
  r.body_mass = io.body_mass;
  r.applied = options.apply;

  const SegmentIdentificationResult part =
      IdentifySegmentParameters(model, Frames(in, 0, r.fit_frames), r.phi_generic, io);
  const Model fitted = ModelWithParameters(model, part.phi);
  r.fit_generic = RootResidualRms(model, in, 0, r.fit_frames);
  r.fit_identified = RootResidualRms(fitted, in, 0, r.fit_frames);
  r.held_out_generic = RootResidualRms(model, in, r.fit_frames, r.held_out_frames);
  r.held_out_identified = RootResidualRms(fitted, in, r.fit_frames, r.held_out_frames);

  r.all = IdentifySegmentParameters(model, Frames(in, 0, T), r.phi_generic, io);
  r.phi = r.all.phi;
  r.model = ModelWithParameters(model, r.phi);
  return r;
}

}  // namespace motid
