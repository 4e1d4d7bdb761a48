// Column kernels of the full torque Jacobian: one body, instantiated for the baseline instruction
// set and, on x86-64 with GCC or Clang, for AVX2 + FMA behind a run-time CPU check (the library
// is built for the baseline, so both versions ship in one binary). The kernels use plain
// pointers and compiler vector types only, no Eigen, so nothing compiled for AVX2 can be shared
// with baseline code.
#include "torque_columns.h"

#include <cassert>
#include <cstring>

#include "isa.h"

#if defined(__GNUC__) || defined(__clang__)
#define MOTID_VECTOR_TYPES 1
#define MOTID_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define MOTID_ALWAYS_INLINE inline
#endif
#if defined(MOTID_VECTOR_TYPES) && defined(MOTID_HAVE_AVX2_KERNELS)
#define MOTID_AVX2_KERNELS 1
#endif

namespace motid::internal {

namespace {

// The rows [r, rows) of the spherical map, one at a time.
MOTID_ALWAYS_INLINE void SphericalMapRows(const double* m, long r, long rows, long stride,
                                          double* c0, double* c1, double* c2) {
  const double* Jr = m;
  const double* W = m + 9;
  const double* W2 = m + 18;
  const double* W1 = m + 27;
  for (; r < rows; ++r) {
    double x0[3], x1[3], x2[3];
    for (int k = 0; k < 3; ++k)
      x0[k] = c0[r + k * stride], x1[k] = c1[r + k * stride], x2[k] = c2[r + k * stride];
    for (int j = 0; j < 3; ++j) {
      double y0 = 0.0, y1 = 0.0, y2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        y0 += x0[k] * Jr[k + 3 * j] + x1[k] * W[k + 3 * j] + x2[k] * W2[k + 3 * j];
        y1 += x1[k] * Jr[k + 3 * j] + x2[k] * W1[k + 3 * j];
        y2 += x2[k] * Jr[k + 3 * j];
      }
      c0[r + j * stride] = y0;
      c1[r + j * stride] = y1;
      c2[r + j * stride] = y2;
    }
  }
}

#ifdef MOTID_VECTOR_TYPES
typedef double Pack2 __attribute__((vector_size(16)));
typedef double Pack4 __attribute__((vector_size(32)));

// Unaligned loads and stores through memcpy (no vector-valued functions, whose ABI would depend
// on the instruction set).
template <typename P>
MOTID_ALWAYS_INLINE void LoadPack(const double* p, P* v) {
  std::memcpy(v, p, sizeof(P));
}
template <typename P>
MOTID_ALWAYS_INLINE void StorePack(const P& v, double* p) {
  std::memcpy(p, &v, sizeof(P));
}

// W rows per step with the vector type P of W doubles; the remaining rows one by one.
template <typename P, int W>
MOTID_ALWAYS_INLINE void SubtreeRowsBody(const double* __restrict BA, int nv,
                                         const double* __restrict tu, const double* __restrict sy,
                                         int r0, int r1, double* __restrict th,
                                         double* __restrict ps, double* __restrict pd) {
  P t[12], y[12];
  for (int l = 0; l < 12; ++l) t[l] = P{} + tu[l], y[l] = P{} + sy[l];
  int r = r0;
  for (; r + W <= r1; r += W) {
    P x0{}, x1{}, z0{}, z1{}, w{};
    for (int l = 0; l < 6; ++l) {
      P b;
      LoadPack(BA + l * nv + r, &b);
      x0 += b * t[l];
      z0 += b * y[l];
    }
    for (int l = 0; l < 6; ++l) {
      P a;
      LoadPack(BA + (6 + l) * nv + r, &a);
      x1 += a * t[6 + l];
      z1 += a * y[6 + l];
      w += a * y[l];
    }
    StorePack(x0 + x1, th + r);
    StorePack(z0 + z1, ps + r);
    StorePack(w, pd + r);
  }
  for (; r < r1; ++r) {
    double x = 0.0, z = 0.0, w = 0.0;
    for (int l = 0; l < 6; ++l) {
      const double b = BA[l * nv + r], a = BA[(6 + l) * nv + r];
      x += b * tu[l] + a * tu[6 + l];
      z += b * sy[l] + a * sy[6 + l];
      w += a * sy[l];
    }
    th[r] = x;
    ps[r] = z;
    pd[r] = w;
  }
}

template <typename P, int W>
MOTID_ALWAYS_INLINE void AncestorRowsBody(const double* __restrict ST, int nv,
                                          const double* __restrict f0, const double* __restrict f1,
                                          int r0, int r1, double* __restrict th,
                                          double* __restrict ps) {
  P g0[6], g1[6];
  for (int l = 0; l < 6; ++l) g0[l] = P{} + f0[l], g1[l] = P{} + f1[l];
  int r = r0;
  for (; r + W <= r1; r += W) {
    P x{}, z{};
    for (int l = 0; l < 6; ++l) {
      P s;
      LoadPack(ST + l * nv + r, &s);
      x += s * g0[l];
      z += s * g1[l];
    }
    StorePack(x, th + r);
    StorePack(z, ps + r);
  }
  for (; r < r1; ++r) {
    double x = 0.0, z = 0.0;
    for (int l = 0; l < 6; ++l) {
      const double s = ST[l * nv + r];
      x += s * f0[l];
      z += s * f1[l];
    }
    th[r] = x;
    ps[r] = z;
  }
}
template <typename P, int Wd>
MOTID_ALWAYS_INLINE void SphericalMapBody(const double* __restrict m, long rows, long stride,
                                          double* c0, double* c1, double* c2) {
  long r = 0;
  for (; r + Wd <= rows; r += Wd) {
    P x0[3], x1[3], x2[3];
    for (int k = 0; k < 3; ++k) {
      LoadPack(c0 + r + k * stride, &x0[k]);
      LoadPack(c1 + r + k * stride, &x1[k]);
      LoadPack(c2 + r + k * stride, &x2[k]);
    }
    for (int j = 0; j < 3; ++j) {
      P y0{}, y1{}, y2{};
      for (int k = 0; k < 3; ++k) {
        const double jr = m[k + 3 * j], w = m[9 + k + 3 * j], w2 = m[18 + k + 3 * j],
                     w1 = m[27 + k + 3 * j];
        y0 += x0[k] * jr + x1[k] * w + x2[k] * w2;
        y1 += x1[k] * jr + x2[k] * w1;
        y2 += x2[k] * jr;
      }
      StorePack(y0, c0 + r + j * stride);
      StorePack(y1, c1 + r + j * stride);
      StorePack(y2, c2 + r + j * stride);
    }
  }
  SphericalMapRows(m, r, rows, stride, c0, c1, c2);
}
#endif  // MOTID_VECTOR_TYPES

void SphericalMapPortable(const double* m, long rows, long stride, double* c0, double* c1,
                          double* c2) {
#ifdef MOTID_VECTOR_TYPES
  SphericalMapBody<Pack2, 2>(m, rows, stride, c0, c1, c2);
#else
  SphericalMapRows(m, 0, rows, stride, c0, c1, c2);
#endif
}

void SubtreeRowsPortable(const double* BA, int nv, const double* tu, const double* sy, int r0,
                         int r1, double* th, double* ps, double* pd) {
#ifdef MOTID_VECTOR_TYPES
  SubtreeRowsBody<Pack2, 2>(BA, nv, tu, sy, r0, r1, th, ps, pd);
#else
  for (int r = r0; r < r1; ++r) {
    double x = 0.0, z = 0.0, w = 0.0;
    for (int l = 0; l < 6; ++l) {
      const double b = BA[l * nv + r], a = BA[(6 + l) * nv + r];
      x += b * tu[l] + a * tu[6 + l];
      z += b * sy[l] + a * sy[6 + l];
      w += a * sy[l];
    }
    th[r] = x;
    ps[r] = z;
    pd[r] = w;
  }
#endif
}

void AncestorRowsPortable(const double* ST, int nv, const double* f0, const double* f1, int r0,
                          int r1, double* th, double* ps) {
#ifdef MOTID_VECTOR_TYPES
  AncestorRowsBody<Pack2, 2>(ST, nv, f0, f1, r0, r1, th, ps);
#else
  for (int r = r0; r < r1; ++r) {
    double x = 0.0, z = 0.0;
    for (int l = 0; l < 6; ++l) {
      const double s = ST[l * nv + r];
      x += s * f0[l];
      z += s * f1[l];
    }
    th[r] = x;
    ps[r] = z;
  }
#endif
}

#ifdef MOTID_AVX2_KERNELS
MOTID_TARGET_AVX2 void SubtreeRowsAvx2(const double* BA, int nv, const double* tu, const double* sy,
                                       int r0, int r1, double* th, double* ps, double* pd) {
  SubtreeRowsBody<Pack4, 4>(BA, nv, tu, sy, r0, r1, th, ps, pd);
}

MOTID_TARGET_AVX2 void AncestorRowsAvx2(const double* ST, int nv, const double* f0,
                                        const double* f1, int r0, int r1, double* th, double* ps) {
  AncestorRowsBody<Pack4, 4>(ST, nv, f0, f1, r0, r1, th, ps);
}

MOTID_TARGET_AVX2 void SphericalMapAvx2(const double* m, long rows, long stride, double* c0,
                                        double* c1, double* c2) {
  SphericalMapBody<Pack4, 4>(m, rows, stride, c0, c1, c2);
}
#endif

}  // namespace

const TorqueColumnKernels& TorqueColumnKernelsFor(Isa isa) {
  static const TorqueColumnKernels baseline{&SubtreeRowsPortable, &AncestorRowsPortable,
                                            &SphericalMapPortable};
#ifdef MOTID_AVX2_KERNELS
  static const TorqueColumnKernels avx2{&SubtreeRowsAvx2, &AncestorRowsAvx2, &SphericalMapAvx2};
  if (isa == Isa::kAvx2Fma) {
    assert(Avx2FmaAvailable());
    return avx2;
  }
#endif
  (void)isa;
  return baseline;
}

}  // namespace motid::internal
