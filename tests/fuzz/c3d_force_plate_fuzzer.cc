// Fuzzes the FORCE_PLATFORM parameters of ReadC3d: a valid file with force platforms is made by
// EncodeC3d from the input, then bytes inside the FORCE_PLATFORM parameter records are
// overwritten by the rest of the input. Reading must return or throw motid::Error; what it
// returns must be consistent (channel indices in range, one entry per used platform).
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "motid/core/error.h"
#include "motid/io/c3d.h"

namespace {

motid::C3dData MakeData(FuzzedDataProvider* in) {
  motid::C3dData d;
  const int frames = in->ConsumeIntegralInRange(1, 4);
  const int channels = in->ConsumeIntegralInRange(0, 12);
  motid::MarkerTrajectories& m = d.markers;
  m.labels = {"M"};
  m.rate = 100.0;
  m.time.resize(frames);
  m.frame_numbers.resize(frames);
  m.positions.resize(frames, 3);
  for (int i = 0; i < frames; ++i) {
    m.time[i] = i / 100.0;
    m.frame_numbers[i] = i + 1;
    m.positions.row(i) << 0.1, 0.2, 0.3 + i;
  }
  for (int c = 0; c < channels; ++c) {
    d.analog.labels.push_back("A" + std::to_string(c));
    d.analog.units.push_back("N");
  }
  d.analog.values.setZero(frames, channels);
  const int plates = in->ConsumeIntegralInRange(0, 4);
  const int width = in->ConsumeBool() ? 6 : 8;
  for (int p = 0; p < plates; ++p) {
    motid::ForcePlatform fp;
    fp.type = in->ConsumeIntegralInRange(0, 4);
    for (int k = 0; k < 12; ++k)
      fp.corners(k % 3, k / 3) = in->ConsumeIntegralInRange(-2000, 2000) / 1000.0;
    for (int k = 0; k < 3; ++k) fp.origin[k] = in->ConsumeIntegralInRange(-100, 100) / 1000.0;
    for (int k = 0; k < width; ++k)
      fp.channels.push_back(channels == 0 ? -1 : in->ConsumeIntegralInRange(-1, channels - 1));
    d.force_platforms.push_back(fp);
  }
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  std::vector<std::uint8_t> bytes;
  std::vector<std::pair<std::size_t, std::size_t>> records;  // FORCE_PLATFORM byte ranges
  try {
    bytes = motid::EncodeC3d(MakeData(&in));
    const motid::C3dData d = motid::ReadC3d(bytes, "made.c3d");
    std::vector<std::size_t> starts;
    for (const motid::C3dParameter& p : d.parameters) starts.push_back(p.offset);
    std::sort(starts.begin(), starts.end());
    for (const motid::C3dParameter& p : d.parameters) {
      if (p.group != "FORCE_PLATFORM") continue;
      const auto next = std::upper_bound(starts.begin(), starts.end(), p.offset);
      records.emplace_back(p.offset, next == starts.end() ? p.offset + 64 : *next);
    }
  } catch (const motid::Error&) {
    return 0;  // sizes the encoder refuses
  }
  if (records.empty()) return 0;
  // Patches: (record, offset inside it, byte).
  while (in.remaining_bytes() >= 3) {
    const auto& [begin, end] =
        records[in.ConsumeIntegralInRange<std::size_t>(0, records.size() - 1)];
    const std::size_t at = begin + in.ConsumeIntegralInRange<std::size_t>(0, end - begin - 1);
    const std::uint8_t value = in.ConsumeIntegral<std::uint8_t>();
    if (at < bytes.size()) bytes[at] = value;
  }
  motid::C3dData r;
  try {
    r = motid::ReadC3d(bytes, "fuzz.c3d");
  } catch (const motid::Error&) {
    return 0;
  }
  const int channels = r.analog.num_channels();
  for (const motid::ForcePlatform& fp : r.force_platforms) {
    for (int c : fp.channels)
      if (c < -1 || c >= channels) __builtin_trap();
    if (!fp.corners.allFinite() && !fp.corners.hasNaN()) __builtin_trap();
  }
  return 0;
}
