// Ready-made models for examples, tests and benchmarks.
#pragma once

#include <cstdint>

#include "motid/model/model.h"

namespace motid {

/// Serial chain of `n` revolute joints. Axes, link offsets and inertias are drawn from `seed`
/// (seed 0: axes cycle z, y, x with 0.1 m offsets and identical links). Gravity -9.81 z.
Model MakeSerialRevoluteChain(int n, std::uint64_t seed = 0);

/// The 5-spherical-joint arm of the paper's Sec. V: each link 3 kg, c = [0 0 0.1] m,
/// Ic = diag(11.2, 11.2, 2.4)e-3 kg m^2, successive joints 0.2 m apart along z. Joint 1 sits at
/// the world origin; the end effector (link "tip", fixed) lies 0.2 m beyond joint 5, so the
/// straight arm reaches [0 0 1]. No gravity.
Model MakeSpherical5Arm();

struct RandomTreeOptions {
  bool free_base = false;  ///< root joint is a free joint
  bool allow_spherical = true;
  bool allow_prismatic = true;
  bool allow_fixed = false;
  bool allow_coupled = false;       ///< coupled joints (RandomCoupledJoint) among the choices
  double branch_probability = 0.3;  ///< chance that a link attaches to a random earlier link
};

/// A coupled joint (OpenSim CustomJoint) with `num_coordinates` coordinates (1 .. 6): random axes,
/// every function type (linear, polynomial, both splines, scaled, composed, constants) drawn
/// from `seed`; smooth on |q| < 4 (spline knots span [-4, 4]).
CoupledJoint RandomCoupledJoint(int num_coordinates, std::uint64_t seed);

/// A random tree of `num_links` links with mixed joint types, reproducible from `seed`.
Model MakeRandomTree(int num_links, std::uint64_t seed, const RandomTreeOptions& options = {});

/// A humanoid-like tree: free-floating pelvis; legs 2 x 6 revolute (hip 3, knee, ankle 2);
/// torso 2; arms 2 x 7 (shoulder 3, elbow, wrist 3); head 2. nv = 6 + 12 + 2 + 14 + 2 = 36.
Model MakeHumanoid();

}  // namespace motid
