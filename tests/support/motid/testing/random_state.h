// Random joint states for tests and benchmarks (fixed seeds).
#pragma once

#include <cstdint>
#include <random>

#include "motid/model/model.h"

namespace motid::testing {

struct State {
  VectorX q, qd, qdd;
};

/// Uniform random coordinates: revolute/prismatic in [-range, range]; rotation vectors of random
/// direction with |q| < max_rotation (default keeps away from |q| = pi, where J_r is fine but the
/// rotation vector wraps). Velocities and accelerations in [-range, range].
State RandomState(const Model& model, std::uint64_t seed, double range = 1.0,
                  double max_rotation = 2.5);

}  // namespace motid::testing
