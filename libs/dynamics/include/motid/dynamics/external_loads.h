// External loads of a trial as OpenSim describes them: an ExternalLoads XML file that names, per
// force, the body it is applied to, the frames its force and point are expressed in, and the
// column prefixes of its force, point and torque in a data file (.mot/.sto) of ground reactions.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "motid/cmtm/data.h"
#include "motid/cmtm/external_wrenches.h"
#include "motid/ident/natural_spline.h"
#include "motid/io/time_table.h"
#include "motid/model/model.h"

namespace motid {

/// One <ExternalForce>. Identifiers are column prefixes: "ground_force_v" selects the three
/// columns whose labels start with it (ground_force_vx, _vy, _vz), in file order. Empty
/// identifiers: no force (then no point) or no torque.
struct ExternalForceSpec {
  std::string name;
  bool applied = true;                        ///< <appliesForce> (or not <isDisabled>)
  std::string applied_to_body;                ///< a link of the model
  std::string force_expressed_in = "ground";  ///< "ground" or a link
  std::string point_expressed_in = "ground";  ///< "ground" or a link
  std::string force_identifier, point_identifier, torque_identifier;
  int line = 0;  ///< line of the element in its file, for messages
};

/// An <ExternalLoads> document.
struct ExternalLoadsSpec {
  std::filesystem::path file;  ///< the XML file itself
  std::vector<ExternalForceSpec> forces;
  /// <datafile>, resolved against the XML file's folder; empty if absent.
  std::filesystem::path data_file;
};

/// Reads an ExternalLoads XML file (OpenSim 3 and 4 forms).
/// @throws motid::Error naming the file, line and element (no ExternalLoads element, a force
/// without applied_to_body or without any identifier, malformed XML).
ExternalLoadsSpec ReadExternalLoads(const std::filesystem::path& path);

/// External loads bound to a model and their data: evaluated at any time as world wrenches.
class ExternalLoads {
 public:
  /// Binds `spec` to `model` (bodies by link name; "ground" is the world) and fits the natural
  /// cubic spline through each column that an identifier selects (OpenSim interpolates external
  /// force data the same way).
  /// @throws motid::Error naming the force and the problem: an unknown body, an identifier that
  /// does not select exactly three columns of `data`, non-finite data.
  ExternalLoads(const ExternalLoadsSpec& spec, const TimeTable& data, const Model& model,
                const std::string& data_name);

  int num_wrenches() const { return static_cast<int>(forces_.size()); }
  double first_time() const { return first_time_; }
  /// Whether a force or point is expressed in a body, so that Evaluate() reads world poses.
  bool needs_poses() const { return needs_poses_; }
  double last_time() const { return last_time_; }

  /// The wrenches at time `t` (clamped to the data's range). A force whose force and point are
  /// both expressed in the body it is applied to stays in that link's frame (it moves with it);
  /// the others are world-fixed, taken to the world with the poses in `data` (forward
  /// kinematics at that time) where a force or point is expressed in a body.
  void Evaluate(double t, const Data& data, std::vector<ExternalWrench>* out) const;

 private:
  struct Bound {
    std::string name;
    int link = -1, force_frame = -1, point_frame = -1;  // -1: ground
    bool has_force = false, has_point = false, has_torque = false;
    int force_col = -1, point_col = -1, torque_col = -1;  // first of three spline signals
  };
  std::vector<Bound> forces_;
  NaturalSpline spline_;
  double first_time_ = 0.0, last_time_ = 0.0;
  bool needs_poses_ = false;
};

/// The three columns of `table` whose labels start with `identifier`, or an error naming
/// `context` when there are not exactly three.
std::array<int, 3> FindIdentifierColumns(const TimeTable& table, const std::string& identifier,
                                         const std::string& context);

}  // namespace motid
