// Inverse dynamics of the 5-spherical-joint arm through an installed motid.
#include <iostream>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/model/builders.h"

int main() {
  const motid::Model model = motid::MakeSpherical5Arm();
  motid::Data data(model);
  const motid::VectorX q = motid::VectorX::LinSpaced(model.nv(), -0.5, 0.5);
  const motid::VectorX qd = motid::VectorX::LinSpaced(model.nv(), 1.0, -1.0);
  const motid::VectorX qdd = motid::VectorX::Constant(model.nv(), 0.5);
  const motid::VectorX& tau = motid::ComputeInverseDynamics(model, q, qd, qdd, &data);
  std::cout << "tau (" << tau.size() << "): " << tau.transpose() << '\n';
  return tau.size() == 15 && tau.allFinite() && tau.norm() > 0.0 ? 0 : 1;
}
