// Conversion of a motid serial model to an Orocos KDL chain, the independent reference for inverse
// dynamics in tests and benchmarks.
#pragma once

#include <kdl/chain.hpp>

#include "motid/model/model.h"

namespace motid::testing {

/// KDL chain with the same joints, placements and inertias. The model must be a serial chain of
/// revolute, prismatic and fixed joints (throws motid::Error otherwise).
KDL::Chain ToKdlChain(const Model& model);

}  // namespace motid::testing
