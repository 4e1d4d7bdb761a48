// The small trajectory optimization the motion tests share: a 3-joint arm moves from rest to
// rest in 1 s so that joint 0 passes 0.8 rad at t = 0.5 s, with a bound |tau_0| <= torque_limit
// and a small acceleration cost on joint 1.
#pragma once

#include <memory>
#include <vector>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/model/builders.h"
#include "motid/motion/terms.h"

namespace motid::testing {

struct ViaProblem {
  Model model = MakeSerialRevoluteChain(3);
  std::shared_ptr<BSplineTrajectory> trajectory;
  std::vector<Term> terms;
  explicit ViaProblem(double torque_limit) {
    BSplineOptions o;
    o.dof = 3;
    o.num_bases = 14;
    o.spacing = 0.1;
    o.start = o.end = BoundaryCondition::kClamped;
    o.start_position = o.end_position = VectorX::Zero(3);
    trajectory = std::make_shared<BSplineTrajectory>(o);
    Term via;
    via.name = "via";
    via.quantity = Quantity::kJointPosition;
    via.coordinate = 0;
    via.target = VectorX::Constant(1, 0.8);
    via.time = 0.5;
    via.weight = 100.0;
    terms.push_back(via);
    Term limit;
    limit.name = "tau0";
    limit.kind = TermKind::kBounds;
    limit.quantity = Quantity::kJointTorque;
    limit.coordinate = 0;
    limit.lower = VectorX::Constant(1, -torque_limit);
    limit.upper = VectorX::Constant(1, torque_limit);
    terms.push_back(limit);
    Term effort;
    effort.name = "effort";
    effort.quantity = Quantity::kJointAcceleration;
    effort.coordinate = 1;
    effort.weight = 1e-3;
    terms.push_back(effort);
  }
};

}  // namespace motid::testing
