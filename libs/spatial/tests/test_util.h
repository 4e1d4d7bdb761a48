#pragma once

#include <random>

#include "motid/spatial/so3.h"
#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

namespace motid::test {

inline Vector6 RandomVector6(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6 v;
  for (int i = 0; i < 6; ++i) v[i] = n(rng);
  return v;
}
inline Vector3 RandomVector3(std::mt19937_64& rng) { return RandomVector6(rng).head<3>(); }
inline Transform RandomTransform(std::mt19937_64& rng) {
  return Transform(ExpSO3(RandomVector3(rng)), RandomVector3(rng));
}

}  // namespace motid::test

namespace motid::test {
inline Vector18 RandomVector18(std::mt19937_64& rng) {
  Vector18 x;
  x << RandomVector6(rng), RandomVector6(rng), RandomVector6(rng);
  return x;
}
}  // namespace motid::test
