#include "motid/model/builders.h"

#include <algorithm>
#include <random>
#include <string>

#include "motid/spatial/so3.h"

namespace motid {

namespace {

Vector3 RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

Matrix3 RandomRotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 3.0);
  return ExpSO3(RandomUnit(rng) * u(rng));
}

SpatialInertia RandomInertia(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double m = 0.5 + 2.0 * u(rng);
  const Vector3 c(0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5));
  const Vector3 d(0.01 + 0.05 * u(rng), 0.01 + 0.05 * u(rng), 0.01 + 0.05 * u(rng));
  // principal moments satisfying the triangle inequality
  const Vector3 moments(d.y() + d.z(), d.x() + d.z(), d.x() + d.y());
  const Matrix3 Q = RandomRotation(rng);
  return SpatialInertia(m, c, Q * moments.asDiagonal() * Q.transpose());
}

SpatialInertia Rod(double mass, double length) {
  const double i = mass * length * length / 12.0;
  return SpatialInertia(mass, Vector3(0, 0, 0.5 * length), Vector3(i, i, 0.01 * i).asDiagonal());
}

CoupledFunction RandomFunction(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (kind) {
    case 0:
      return LinearFunction(u(rng), 0.3 * u(rng));
    case 1:
      return PolynomialFunction({0.05 * u(rng), 0.2 * u(rng), u(rng), 0.2 * u(rng)});
    case 2:
    case 3: {
      std::vector<double> x, y;
      for (int k = 0; k < 7; ++k) {
        x.push_back(-4.0 + 8.0 * k / 6.0 + 0.3 * u(rng));
        y.push_back(0.4 * u(rng));
      }
      return kind == 2 ? SimmSpline(x, y) : NaturalCubicSpline(x, y);
    }
    case 4:
      return Multiplied(LinearFunction(u(rng), 0.1 * u(rng)), 1.5 * u(rng));
    default:
      return Composed(PolynomialFunction({0.3 * u(rng), u(rng), 0.1 * u(rng)}),
                      SimmSpline({-4.0, -1.5, 0.2, 2.0, 4.0},
                                 {-3.0 + 0.2 * u(rng), -1.0, 0.1 * u(rng), 1.2, 3.5}));
  }
}

}  // namespace

CoupledJoint RandomCoupledJoint(int num_coordinates, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> kind(0, 5), coord(0, num_coordinates - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  CoupledJoint j;
  j.num_coordinates = num_coordinates;
  for (int k = 0; k < 6; ++k) {
    CoupledAxis& a = j.axes[k];
    a.axis = RandomUnit(rng);
    // The first coordinates drive the first axes so that each drives at least one; the rest
    // are random or constant.
    a.coordinate = k < num_coordinates ? k : (u(rng) < 0.25 ? -1 : coord(rng));
    a.function =
        a.coordinate < 0 ? ConstantFunction(0.2 * (u(rng) - 0.5)) : RandomFunction(rng, kind(rng));
  }
  std::shuffle(j.axes.begin(), j.axes.begin() + 3, rng);
  std::shuffle(j.axes.begin() + 3, j.axes.end(), rng);
  return j;
}

Model MakeSerialRevoluteChain(int n, std::uint64_t seed) {
  ModelBuilder b("serial" + std::to_string(n));
  std::mt19937_64 rng(seed);
  for (int i = 0; i < n; ++i) {
    if (seed == 0) {
      const Vector3 axes[3] = {Vector3::UnitZ(), Vector3::UnitY(), Vector3::UnitX()};
      b.AddLink(
          "link" + std::to_string(i + 1), i - 1, RevoluteJoint{axes[i % 3]},
          Transform(Matrix3::Identity(), Vector3(0, 0, i == 0 ? 0.0 : 0.1)),
          SpatialInertia(1.0, Vector3(0.02, 0.01, 0.05), Vector3(0.004, 0.005, 0.002).asDiagonal()),
          "joint" + std::to_string(i + 1));
    } else {
      std::uniform_real_distribution<double> u(-0.2, 0.2);
      b.AddLink("link" + std::to_string(i + 1), i - 1, RevoluteJoint{RandomUnit(rng)},
                Transform(RandomRotation(rng), Vector3(u(rng), u(rng), u(rng))), RandomInertia(rng),
                "joint" + std::to_string(i + 1));
    }
  }
  return b.Finalize();
}

Model MakeSpherical5Arm() {
  ModelBuilder b("spherical5");
  b.SetGravity(Vector3::Zero());
  const SpatialInertia I(3.0, Vector3(0, 0, 0.1), Vector3(11.2e-3, 11.2e-3, 2.4e-3).asDiagonal());
  int parent = -1;
  for (int i = 0; i < 5; ++i) {
    const Vector3 p(0, 0, i == 0 ? 0.0 : 0.2);
    parent = b.AddLink("link" + std::to_string(i + 1), parent, SphericalJoint{},
                       Transform(Matrix3::Identity(), p), I, "joint" + std::to_string(i + 1));
  }
  b.AddLink("tip", parent, FixedJoint{}, Transform(Matrix3::Identity(), Vector3(0, 0, 0.2)),
            SpatialInertia(), "tip_joint");
  return b.Finalize();
}

Model MakeRandomTree(int num_links, std::uint64_t seed, const RandomTreeOptions& o) {
  ModelBuilder b("random" + std::to_string(num_links) + "_" + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_real_distribution<double> off(-0.3, 0.3);
  for (int i = 0; i < num_links; ++i) {
    int parent = i - 1;
    if (i > 1 && u(rng) < o.branch_probability)
      parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    Joint joint;
    if (i == 0 && o.free_base) {
      joint = FreeJoint{};
    } else {
      std::vector<int> kinds = {1};  // revolute always allowed
      if (o.allow_prismatic) kinds.push_back(2);
      if (o.allow_spherical) kinds.push_back(3);
      if (o.allow_fixed) kinds.push_back(0);
      if (o.allow_coupled) kinds.push_back(4);
      const int kind = kinds[std::uniform_int_distribution<int>(0, kinds.size() - 1)(rng)];
      switch (kind) {
        case 0:
          joint = FixedJoint{};
          break;
        case 1:
          joint = RevoluteJoint{RandomUnit(rng)};
          break;
        case 2:
          joint = PrismaticJoint{RandomUnit(rng)};
          break;
        case 4:
          joint = RandomCoupledJoint(1 + static_cast<int>(rng() % 6), rng());
          break;
        default:
          joint = SphericalJoint{};
          break;
      }
    }
    b.AddLink("link" + std::to_string(i), parent, joint,
              Transform(RandomRotation(rng), Vector3(off(rng), off(rng), off(rng))),
              RandomInertia(rng), "joint" + std::to_string(i));
  }
  return b.Finalize();
}

Model MakeHumanoid() {
  ModelBuilder b("humanoid");
  const Matrix3 I3 = Matrix3::Identity();
  auto box = [](double m, double x, double y, double z, const Vector3& c) {
    const Vector3 d(m * (y * y + z * z) / 12.0, m * (x * x + z * z) / 12.0,
                    m * (x * x + y * y) / 12.0);
    return SpatialInertia(m, c, d.asDiagonal());
  };
  struct Segment {
    Vector3 axis;
    Vector3 offset;  // joint position in the previous link of the chain
    SpatialInertia inertia;
  };
  auto chain = [&](int parent, const std::string& prefix, const std::vector<Segment>& segments) {
    int p = parent;
    for (size_t k = 0; k < segments.size(); ++k) {
      p = b.AddLink(prefix + "_link" + std::to_string(k + 1), p, RevoluteJoint{segments[k].axis},
                    Transform(I3, segments[k].offset), segments[k].inertia,
                    prefix + "_joint" + std::to_string(k + 1));
    }
    return p;
  };
  const Vector3 X = Vector3::UnitX(), Y = Vector3::UnitY(), Z = Vector3::UnitZ(),
                O = Vector3::Zero();
  const SpatialInertia small(0.5, O, Vector3(1e-3, 1e-3, 1e-3).asDiagonal());
  const int pelvis = b.AddLink("pelvis", -1, FreeJoint{}, Transform(I3, Vector3(0, 0, 0.95)),
                               box(10.0, 0.2, 0.3, 0.15, O), "root");
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    chain(pelvis, side == 0 ? "left_leg" : "right_leg",
          {{Z, Vector3(0, 0.1 * s, -0.05), small},
           {X, O, small},
           {Y, O, Rod(7.0, -0.4)},
           {Y, Vector3(0, 0, -0.4), Rod(3.5, -0.4)},
           {Y, Vector3(0, 0, -0.4), small},
           {X, O, box(1.0, 0.2, 0.08, 0.05, Vector3(0.05, 0, -0.05))}});
  }
  const int torso = chain(
      pelvis, "torso",
      {{Y, Vector3(0, 0, 0.1), small}, {Z, O, box(20.0, 0.2, 0.35, 0.45, Vector3(0, 0, 0.25))}});
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    chain(torso, side == 0 ? "left_arm" : "right_arm",
          {{Y, Vector3(0, 0.22 * s, 0.45), small},
           {X, O, small},
           {Z, O, Rod(2.0, -0.28)},
           {Y, Vector3(0, 0, -0.28), Rod(1.2, -0.25)},
           {Z, Vector3(0, 0, -0.25), small},
           {Y, O, small},
           {X, O, box(0.4, 0.05, 0.08, 0.15, Vector3(0, 0, -0.07))}});
  }
  chain(torso, "head",
        {{Z, Vector3(0, 0, 0.5), small}, {Y, O, box(4.0, 0.18, 0.16, 0.22, Vector3(0, 0, 0.12))}});
  return b.Finalize();
}

}  // namespace motid
