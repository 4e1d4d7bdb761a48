#include "motid/dynamics/run_dynamics.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/core/file_extension.h"
#include "motid/dynamics/external_loads.h"
#include "motid/dynamics/plate_loads.h"
#include "motid/io/c3d.h"
#include "motid/io/csv.h"
#include "motid/io/force_plates.h"
#include "motid/io/opensim_table.h"
#include "motid/model/model_file.h"

namespace motid {
namespace {

// A motid trajectory file (trajectory_file.h: q:, qd:, qdd:, tau: columns) as a coordinates
// table: its q columns under the coordinates' names; a table without such columns as it is.
TimeTable QColumns(const TimeTable& table) {
  const auto is_q = [](const std::string& label) { return label.starts_with("q:"); };
  if (std::none_of(table.labels.begin(), table.labels.end(), is_q)) return table;
  TimeTable q = table;
  q.labels.clear();
  if (!q.in_degrees.known())  // the trajectory file's units are SI: radians
    q.in_degrees = InDegrees(InDegrees::State::kNo, "a trajectory file (q: columns, radians)");
  std::vector<int> columns;
  for (int c = 0; c < table.num_columns(); ++c) {
    if (!is_q(table.labels[c])) continue;
    q.labels.push_back(table.labels[c].substr(2));
    columns.push_back(c);
  }
  q.values.resize(table.values.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k)
    q.values.col(static_cast<Eigen::Index>(k)) = table.values.col(columns[k]);
  return q;
}

TimeTable ReadCoordinates(const std::filesystem::path& path) {
  const std::string ext = LowerCaseExtension(path);
  if (ext == ".mot" || ext == ".sto") return ReadOpenSimTable(path);
  if (ext == ".csv") return QColumns(ReadCsv(path));
  throw Error(path.string() + ": coordinates must be a .mot, .sto or .csv file");
}

Eigen::Vector3d Rms(const Eigen::MatrixX3d& x) {
  if (x.rows() == 0) return Eigen::Vector3d::Zero();
  return (x.colwise().squaredNorm() / static_cast<double>(x.rows())).cwiseSqrt().transpose();
}

// The processed trial and its loads at each frame, for ReduceResiduals.
ResidualReductionInput ReductionInput(const Model& model, const TrialDynamicsResult& r,
                                      const ExternalLoads* loads) {
  ResidualReductionInput in;
  in.time = r.time;
  in.q = r.q;
  in.qd = r.qd;
  in.qdd = r.qdd;
  in.rotational = r.rotational;
  Data d(model);
  const VectorX zero = VectorX::Zero(model.nv());
  in.loads.resize(static_cast<std::size_t>(r.time.size()));
  for (int k = 0; k < r.time.size(); ++k) {
    if (!loads || loads->num_wrenches() == 0) continue;
    if (loads->needs_poses())
      ComputeForwardKinematics(model, r.q.row(k).transpose(), zero, zero, &d);
    loads->Evaluate(r.time[k], d, &in.loads[static_cast<std::size_t>(k)]);
  }
  return in;
}

}  // namespace

bool DynamicsRequest::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (model.empty()) return fail("no model file");
  if (coordinates.empty()) return fail("no coordinates file");
  if (!external_loads.empty() && !c3d.empty())
    return fail("give the loads as an ExternalLoads file or as C3D force plates, not both");
  if (!(plate_cop_threshold >= 0.0) || !std::isfinite(plate_cop_threshold))
    return fail("the plate threshold must be a finite number >= 0 [N]");
  if (reduce_residuals && !reduce_residuals->IsValid(error)) return false;
  if (segment_parameters && !segment_parameters->IsValid(error)) return false;
  return trial.IsValid(error);
}

DynamicsRequest RequestFromSetup(const InverseDynamicsSetup& setup) {
  DynamicsRequest r;
  r.model = setup.model_file;
  r.coordinates = setup.coordinates_file;
  r.coordinates_in_degrees = setup.coordinates_in_degrees;
  r.external_loads = setup.external_loads_file;
  r.trial.cutoff_hz = setup.cutoff_hz;
  if (setup.time_range) {
    r.trial.start_time = setup.time_range->first;
    r.trial.end_time = setup.time_range->second;
  }
  return r;
}

DynamicsReport RunDynamics(const DynamicsRequest& request) {
  std::string why;
  if (!request.IsValid(&why)) throw Error("dynamics: " + why);
  DynamicsReport report;
  const LoadedModel loaded = LoadModel(request.model);
  report.model_format = loaded.format;
  const Model& model = loaded.model;
  ModelCoordinates names;
  names.default_q = VectorX::Zero(model.nv());
  for (const OsimCoordinate& c : loaded.coordinates) {
    names.names.push_back(c.name);
    if (c.index >= 0 && c.index < model.nv()) names.default_q[c.index] = c.default_value;
  }

  TimeTable coordinates = ReadCoordinates(request.coordinates);
  if (coordinates.name.empty()) coordinates.name = request.coordinates.string();
  if (coordinates.Metadata("inDegrees").empty() && request.coordinates_in_degrees &&
      static_cast<bool>(coordinates.in_degrees) != *request.coordinates_in_degrees) {
    coordinates.in_degrees = *request.coordinates_in_degrees;
    report.notes.push_back(request.coordinates.string() + ": angles taken as " +
                           (*request.coordinates_in_degrees ? "degrees" : "radians") +
                           " (the file has no inDegrees line)");
  }

  std::optional<ExternalLoads> loads;
  if (!request.external_loads.empty()) {
    const ExternalLoadsSpec spec = ReadExternalLoads(request.external_loads);
    if (spec.data_file.empty())
      throw Error(request.external_loads.string() + ": no <datafile> with the loads' data");
    loads.emplace(spec, ReadOpenSimTable(spec.data_file), model, spec.data_file.string());
  } else if (!request.c3d.empty()) {
    const C3dData c3d = ReadC3d(request.c3d);
    ForcePlateOptions fo;
    fo.cop_threshold = request.plate_cop_threshold;
    const ForcePlateData plates = ComputeForcePlates(c3d, request.c3d.string(), fo);
    if (plates.plates.empty()) throw Error(request.c3d.string() + ": the file has no force plates");
    std::vector<std::string> bodies = request.plate_bodies;
    if (bodies.empty()) bodies.assign(plates.plates.size(), "auto");
    if (bodies.size() != plates.plates.size())
      throw Error(request.c3d.string() + ": " + std::to_string(bodies.size()) +
                  " plate bodies given for " + std::to_string(plates.plates.size()) + " plates");
    if (std::find(bodies.begin(), bodies.end(), "auto") != bodies.end()) {
      // Each foot body with the points where its children join it (the toes of a calcaneus).
      std::vector<std::string> candidates;
      std::vector<std::vector<Vector3>> points;
      for (const std::string& b : request.foot_bodies) {
        const int link = model.FindLink(b);
        if (link < 0) continue;
        candidates.push_back(b);
        points.emplace_back();
        for (int c = link + 1; c < model.num_links(); ++c)
          if (model.parent(c) == link) points.back().push_back(model.link(c).placement.p);
      }
      if (candidates.empty())
        throw Error("dynamics: none of the foot bodies to assign plates to is a link of " +
                    request.model.string());
      // Poses of the raw (unfiltered) coordinates at each plate sample's time.
      TrialDynamicsOptions raw = request.trial;
      raw.cutoff_hz = -1.0;
      raw.start_time = -std::numeric_limits<double>::infinity();
      raw.end_time = std::numeric_limits<double>::infinity();
      const TrialDynamicsResult kin = ComputeTrialDynamics(model, names, coordinates, nullptr, raw);
      Data d(model);
      const VectorX zero = VectorX::Zero(model.nv());
      auto poses = [&](double t, std::vector<Transform>* out) {
        int k = 0;
        while (k + 1 < kin.time.size() && kin.time[k + 1] <= t) ++k;
        ComputeForwardKinematics(model, kin.q.row(k).transpose(), zero, zero, &d);
        *out = d.pose;
      };
      PlateAssignmentOptions po;
      po.contact_threshold = std::max(request.plate_cop_threshold, 20.0);
      const std::vector<std::string> found =
          AssignPlatesToBodies(model, plates, candidates, points, poses, po);
      for (std::size_t p = 0; p < bodies.size(); ++p) {
        if (bodies[p] != "auto") continue;
        bodies[p] = found[p];
        report.notes.push_back(
            "force plate " + std::to_string(p + 1) + ": " +
            (found[p].empty() ? std::string("no foot on it, left out") : "on " + found[p]));
      }
    }
    report.plate_bodies = bodies;
    const TimeTable table =
        TimeTableOfForcePlates(plates, {ForcePlatePoint::kCop, LengthUnit::kMetre});
    loads.emplace(PlateLoadsSpec(bodies, static_cast<int>(bodies.size())), table, model,
                  request.c3d.string());
  }

  report.result =
      ComputeTrialDynamics(model, names, coordinates, loads ? &*loads : nullptr, request.trial);
  for (const std::string& m : report.result.missing_coordinates)
    report.notes.push_back("coordinate " + m + " is not in " + request.coordinates.string() +
                           ": held at its default value");
  report.residual_force_rms = Rms(report.result.residual_force);
  report.residual_moment_rms = Rms(report.result.residual_moment);
  report.residual_force_peak = report.result.residual_force.cwiseAbs().colwise().maxCoeff();
  report.residual_moment_peak = report.result.residual_moment.cwiseAbs().colwise().maxCoeff();
  if (request.reduce_residuals || request.segment_parameters) {
    const ResidualReductionInput in =
        ReductionInput(model, report.result, loads ? &*loads : nullptr);
    if (request.segment_parameters)
      report.segments = IdentifyTrialSegments(model, in, *request.segment_parameters);
    if (request.reduce_residuals)
      report.reduction = ReduceResiduals(
          report.segments && request.segment_parameters->apply ? report.segments->model : model, in,
          *request.reduce_residuals);
  }
  return report;
}

}  // namespace motid
