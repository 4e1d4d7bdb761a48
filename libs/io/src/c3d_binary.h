// Number encodings of the three C3D processor formats.
#pragma once

#include <cstdint>

#include "motid/io/c3d.h"

namespace motid::internal {

/// Value of a VAX F-floating number whose two 16-bit words, in file order, are `word0` (sign,
/// exponent, high fraction bits) and `word1` (low fraction bits). Zero exponent reads as 0.
double DecodeVaxFloat(std::uint16_t word0, std::uint16_t word1);

/// The two 16-bit words of the VAX F-floating number nearest to `x`; values beyond the VAX range
/// saturate, values too small for it become 0. `x` must not be NaN.
void DoubleToVax(double x, std::uint16_t* word0, std::uint16_t* word1);

/// Reads and writes 16-bit integers and 32-bit reals in one processor format. Callers check that
/// the bytes are in range.
class C3dCodec {
 public:
  explicit C3dCodec(C3dProcessor processor) : processor_(processor) {}
  C3dProcessor processor() const { return processor_; }

  std::uint16_t U16(const std::uint8_t* p) const {
    return big_endian() ? static_cast<std::uint16_t>(p[0] << 8 | p[1])
                        : static_cast<std::uint16_t>(p[1] << 8 | p[0]);
  }
  std::int16_t I16(const std::uint8_t* p) const { return static_cast<std::int16_t>(U16(p)); }
  double Real(const std::uint8_t* p) const;

  void PutU16(std::uint16_t v, std::uint8_t* p) const {
    if (big_endian()) {
      p[0] = static_cast<std::uint8_t>(v >> 8);
      p[1] = static_cast<std::uint8_t>(v);
    } else {
      p[0] = static_cast<std::uint8_t>(v);
      p[1] = static_cast<std::uint8_t>(v >> 8);
    }
  }
  void PutI16(std::int16_t v, std::uint8_t* p) const { PutU16(static_cast<std::uint16_t>(v), p); }
  /// Stores `x` as a 32-bit real (rounded to float precision; NaN is not representable in DEC).
  void PutReal(double x, std::uint8_t* p) const;

 private:
  bool big_endian() const { return processor_ == C3dProcessor::kMips; }
  C3dProcessor processor_;
};

}  // namespace motid::internal
