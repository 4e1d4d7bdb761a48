// Central finite differences and error metrics for derivative tests.
#pragma once

#include <functional>

#include "motid/spatial/types.h"

namespace motid::testing {

/// d f / d x by central differences with step h (column j perturbs x_j).
MatrixX CentralDifference(const std::function<VectorX(const VectorX&)>& f, const VectorX& x,
                          double h = 1e-6);

/// max |a - b| / max(1, max |b|): absolute for O(1) data, relative for large data.
double MaxError(const MatrixX& a, const MatrixX& b);

}  // namespace motid::testing
