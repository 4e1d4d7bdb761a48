#include "c3d_binary.h"

#include <bit>
#include <cmath>

namespace motid::internal {

// VAX F-floating: bit 15 of word0 is the sign, bits 14..7 the exponent e (excess 128), bits 6..0
// and word1 the 23 fraction bits f below a hidden leading bit; the value is
// 0.1f (binary) * 2^(e - 128) = (2^23 + f) * 2^(e - 152), and e = 0 means zero.
double DecodeVaxFloat(std::uint16_t word0, std::uint16_t word1) {
  const std::uint32_t bits = static_cast<std::uint32_t>(word0) << 16 | word1;
  const int e = static_cast<int>((bits >> 23) & 0xff);
  if (e == 0) return 0.0;
  const double magnitude = std::ldexp(static_cast<double>((bits & 0x7fffff) | 0x800000), e - 152);
  return (bits >> 31) ? -magnitude : magnitude;
}

void DoubleToVax(double x, std::uint16_t* word0, std::uint16_t* word1) {
  *word0 = 0;
  *word1 = 0;
  if (x == 0.0 || std::isnan(x)) return;
  const std::uint32_t sign = x < 0.0 ? 1u : 0u;
  int exponent = 0;
  // x = m * 2^exponent with m in [0.5, 1); 24 bits of m make the hidden bit and the fraction.
  const double m = std::frexp(std::fabs(x), &exponent);
  double scaled = std::nearbyint(std::ldexp(m, 24));
  if (scaled >= 16777216.0) {  // rounding carried into a new bit
    scaled /= 2.0;
    ++exponent;
  }
  int e = exponent + 128;
  std::uint32_t fraction = static_cast<std::uint32_t>(scaled) & 0x7fffff;
  if (e < 1) return;  // below the smallest VAX number
  if (e > 255 || std::isinf(x)) {
    e = 255;
    fraction = 0x7fffff;
  }
  const std::uint32_t bits = sign << 31 | static_cast<std::uint32_t>(e) << 23 | fraction;
  *word0 = static_cast<std::uint16_t>(bits >> 16);
  *word1 = static_cast<std::uint16_t>(bits);
}

double C3dCodec::Real(const std::uint8_t* p) const {
  switch (processor_) {
    case C3dProcessor::kDec:
      return DecodeVaxFloat(U16(p), U16(p + 2));
    case C3dProcessor::kMips:
      return std::bit_cast<float>(static_cast<std::uint32_t>(p[0]) << 24 |
                                  static_cast<std::uint32_t>(p[1]) << 16 |
                                  static_cast<std::uint32_t>(p[2]) << 8 | p[3]);
    case C3dProcessor::kIntel:
      break;
  }
  return std::bit_cast<float>(static_cast<std::uint32_t>(p[3]) << 24 |
                              static_cast<std::uint32_t>(p[2]) << 16 |
                              static_cast<std::uint32_t>(p[1]) << 8 | p[0]);
}

void C3dCodec::PutReal(double x, std::uint8_t* p) const {
  if (processor_ == C3dProcessor::kDec) {
    std::uint16_t w0 = 0, w1 = 0;
    DoubleToVax(x, &w0, &w1);
    PutU16(w0, p);
    PutU16(w1, p + 2);
    return;
  }
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(static_cast<float>(x));
  if (processor_ == C3dProcessor::kMips) {
    p[0] = static_cast<std::uint8_t>(bits >> 24);
    p[1] = static_cast<std::uint8_t>(bits >> 16);
    p[2] = static_cast<std::uint8_t>(bits >> 8);
    p[3] = static_cast<std::uint8_t>(bits);
  } else {
    p[0] = static_cast<std::uint8_t>(bits);
    p[1] = static_cast<std::uint8_t>(bits >> 8);
    p[2] = static_cast<std::uint8_t>(bits >> 16);
    p[3] = static_cast<std::uint8_t>(bits >> 24);
  }
}

}  // namespace motid::internal
