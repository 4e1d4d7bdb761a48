// Column kernels of the full torque Jacobian (private header).
//
// Column c of dtau/dtheta, dtau/dpsi, dtau/dpsidot (coordinate c of link k) has two kinds of
// non-zero rows (Eq. 78): rows r of k and of its subtree, [b_r a_r] . [T_c; U_c],
// [b_r a_r] . [S_c; Y_c] and a_r . S_c, and rows of the strict ancestors of k, S_r . F_c. The
// row factors are stored by coordinate (BA column-major nv x 12, ST column-major nv x 6), so a
// column is a set of short dot products that run down contiguous rows, evaluated several rows
// at a time.
#pragma once

#include "isa.h"

namespace motid::internal {

/// Subtree rows [r0, r1) of column c: th[r] = [b a]_r . tu, ps[r] = [b a]_r . sy,
/// pd[r] = a_r . sy[0..6) for tu = [T_c; U_c], sy = [S_c; Y_c] (12 each).
using SubtreeRowsKernel = void (*)(const double* BA, int nv, const double* tu, const double* sy,
                                   int r0, int r1, double* th, double* ps, double* pd);

/// Ancestor rows [r0, r1) of column c: th[r] = S_r . f0, ps[r] = S_r . f1 for the theta and psi
/// force columns f0, f1 of c (6 each).
using AncestorRowsKernel = void (*)(const double* ST, int nv, const double* f0, const double* f1,
                                    int r0, int r1, double* th, double* ps);

/// The coordinate map of one spherical joint applied to the 9 columns of its variables in
/// `rows` rows: [C0 C1 C2] <- [C0 C1 C2] Q with Q = [Jr 0 0; W Jr 0; W2 W1 Jr] (3x3 blocks of
/// ComputeCoordinateMap), where Ck holds 3 columns `stride` apart starting at ck and m holds
/// Jr, W, W2, W1 column-major (36 numbers).
using SphericalMapKernel = void (*)(const double* m, long rows, long stride, double* c0, double* c1,
                                    double* c2);

struct TorqueColumnKernels {
  SubtreeRowsKernel subtree_rows;
  AncestorRowsKernel ancestor_rows;
  SphericalMapKernel spherical_map;
};

/// The kernels for an instruction set (kAvx2Fma only if Avx2FmaAvailable()): two rows per step
/// with the baseline set (one without compiler vector types), four with AVX2 + FMA.
const TorqueColumnKernels& TorqueColumnKernelsFor(Isa isa);

}  // namespace motid::internal
