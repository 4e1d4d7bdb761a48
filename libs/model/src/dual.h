// Forward-mode dual numbers with a fixed number of partials, nestable (Dual<Dual<double, N>, 1>
// carries second derivatives). Private to motid_model; no heap memory.
#pragma once

#include <array>
#include <cmath>

namespace motid::internal {

template <typename S, int N>
struct Dual {
  S a{};                 ///< value
  std::array<S, N> v{};  ///< partials

  Dual() = default;
  Dual(double x) : a(x) {}  // NOLINT: constants promote implicitly, as for double
  Dual(const S& x, int k) : a(x) { v[k] = S(1.0); }
};

template <typename S>
struct IsDual {
  static constexpr bool value = false;
};
template <typename S, int N>
struct IsDual<Dual<S, N>> {
  static constexpr bool value = true;
};

template <typename S, int N>
Dual<S, N> operator+(const Dual<S, N>& x, const Dual<S, N>& y) {
  Dual<S, N> r;
  r.a = x.a + y.a;
  for (int k = 0; k < N; ++k) r.v[k] = x.v[k] + y.v[k];
  return r;
}
template <typename S, int N>
Dual<S, N> operator-(const Dual<S, N>& x, const Dual<S, N>& y) {
  Dual<S, N> r;
  r.a = x.a - y.a;
  for (int k = 0; k < N; ++k) r.v[k] = x.v[k] - y.v[k];
  return r;
}
template <typename S, int N>
Dual<S, N> operator-(const Dual<S, N>& x) {
  Dual<S, N> r;
  r.a = -x.a;
  for (int k = 0; k < N; ++k) r.v[k] = -x.v[k];
  return r;
}
template <typename S, int N>
Dual<S, N> operator*(const Dual<S, N>& x, const Dual<S, N>& y) {
  Dual<S, N> r;
  r.a = x.a * y.a;
  for (int k = 0; k < N; ++k) r.v[k] = x.a * y.v[k] + x.v[k] * y.a;
  return r;
}
template <typename S, int N>
Dual<S, N> operator*(double s, const Dual<S, N>& x) {
  Dual<S, N> r;
  r.a = s * x.a;
  for (int k = 0; k < N; ++k) r.v[k] = s * x.v[k];
  return r;
}
template <typename S, int N>
Dual<S, N> operator*(const Dual<S, N>& x, double s) {
  return s * x;
}
template <typename S, int N>
Dual<S, N> operator+(const Dual<S, N>& x, double s) {
  Dual<S, N> r = x;
  r.a = r.a + s;
  return r;
}
template <typename S, int N>
Dual<S, N> operator+(double s, const Dual<S, N>& x) {
  return x + s;
}
template <typename S, int N>
Dual<S, N> operator-(const Dual<S, N>& x, double s) {
  return x + (-s);
}
template <typename S, int N>
Dual<S, N> operator-(double s, const Dual<S, N>& x) {
  return (-x) + s;
}
template <typename S, int N>
Dual<S, N>& operator+=(Dual<S, N>& x, const Dual<S, N>& y) {
  return x = x + y;
}

inline double Value(double x) { return x; }
template <typename S, int N>
double Value(const Dual<S, N>& x) {
  return Value(x.a);
}
template <typename S, int N>
bool operator<(const Dual<S, N>& x, double s) {
  return Value(x) < s;
}

template <typename S, int N>
Dual<S, N> sin(const Dual<S, N>& x) {
  using std::cos;
  using std::sin;
  Dual<S, N> r;
  r.a = sin(x.a);
  const S c = cos(x.a);
  for (int k = 0; k < N; ++k) r.v[k] = c * x.v[k];
  return r;
}
template <typename S, int N>
Dual<S, N> cos(const Dual<S, N>& x) {
  using std::cos;
  using std::sin;
  Dual<S, N> r;
  r.a = cos(x.a);
  const S s = -sin(x.a);
  for (int k = 0; k < N; ++k) r.v[k] = s * x.v[k];
  return r;
}

}  // namespace motid::internal
