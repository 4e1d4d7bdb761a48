// Run-time choice of the instruction set for the Jacobian kernels (private header).
//
// The library is built for the baseline instruction set (so that it links with prebuilt Eigen
// users such as KDL and Ceres). On x86-64 with GCC or Clang the Jacobian pass and the column
// kernels are also compiled for AVX2 + FMA, as functions with a target attribute, and run when
// the CPU has both; the two versions compute the same quantities and differ in rounding only.
#pragma once

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/cmtm/jacobians.h"
#include "motid/model/model.h"

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define MOTID_HAVE_AVX2_KERNELS 1
#define MOTID_TARGET_AVX2 __attribute__((target("avx2,fma")))
#endif

namespace motid::internal {

enum class Isa { kBaseline, kAvx2Fma };

/// True when the AVX2 + FMA versions are built and the CPU runs them.
inline bool Avx2FmaAvailable() {
#ifdef MOTID_HAVE_AVX2_KERNELS
  static const bool available = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return available;
#else
  return false;
#endif
}

/// The instruction set the public functions use.
inline Isa SelectedIsa() { return Avx2FmaAvailable() ? Isa::kAvx2Fma : Isa::kBaseline; }

/// ComputeJacobianTerms with a given instruction set (kAvx2Fma only if Avx2FmaAvailable()).
void ComputeJacobianTermsFor(Isa isa, const Model& model, const Eigen::Ref<const VectorX>& q,
                             const Eigen::Ref<const VectorX>& qd,
                             const Eigen::Ref<const VectorX>& qdd, JacobianTermsKind kind,
                             Data* data);

}  // namespace motid::internal
