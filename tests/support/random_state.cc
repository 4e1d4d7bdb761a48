#include "motid/testing/random_state.h"

namespace motid::testing {

State RandomState(const Model& model, std::uint64_t seed, double range, double max_rotation) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-range, range);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, max_rotation);
  State s{VectorX(model.nv()), VectorX(model.nv()), VectorX(model.nv())};
  for (int i = 0; i < model.nv(); ++i) {
    s.q[i] = u(rng);
    s.qd[i] = u(rng);
    s.qdd[i] = u(rng);
  }
  for (const Link& l : model.links()) {
    const JointType t = TypeOf(l.joint);
    if (t == JointType::kSpherical || t == JointType::kFree) {
      const int r = l.idx_v + (t == JointType::kFree ? 3 : 0);
      Vector3 d(n(rng), n(rng), n(rng));
      s.q.segment<3>(r) = d.normalized() * angle(rng);
    }
  }
  return s;
}

}  // namespace motid::testing
