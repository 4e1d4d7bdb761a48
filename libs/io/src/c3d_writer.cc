#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "c3d_binary.h"
#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/io/c3d.h"

namespace motid {
namespace {

constexpr std::size_t kBlock = 512;
constexpr std::size_t kMaxArray = 255;  // a dimension is one byte

[[noreturn]] void Fail(const std::string& message) { throw Error("EncodeC3d: " + message); }

// Appends group and parameter records in one processor format.
class ParameterWriter {
 public:
  explicit ParameterWriter(const internal::C3dCodec& codec) : codec_(codec) {}

  void Group(int id, const std::string& name) { Record(name, -id, {}); }
  void Integers(int group, const std::string& name, const std::vector<int>& values,
                std::vector<int> dims) {
    std::vector<std::uint8_t> data(values.size() * 2);
    for (std::size_t i = 0; i < values.size(); ++i)
      codec_.PutI16(static_cast<std::int16_t>(values[i]), data.data() + 2 * i);
    Parameter(group, name, 2, dims, data);
  }
  void Reals(int group, const std::string& name, const std::vector<double>& values,
             std::vector<int> dims) {
    std::vector<std::uint8_t> data(values.size() * 4);
    for (std::size_t i = 0; i < values.size(); ++i) codec_.PutReal(values[i], data.data() + 4 * i);
    Parameter(group, name, 4, dims, data);
  }
  void Integer(int group, const std::string& name, int value) {
    Integers(group, name, {value}, {});
  }
  void Real(int group, const std::string& name, double value) { Reals(group, name, {value}, {}); }
  void Strings(int group, const std::string& name, const std::vector<std::string>& values) {
    std::size_t width = 1;
    for (const std::string& s : values) width = std::max(width, s.size());
    if (width > kMaxArray) Fail(name + ": a string is longer than 255 characters");
    std::vector<std::uint8_t> data(width * values.size(), ' ');
    for (std::size_t i = 0; i < values.size(); ++i)
      std::copy(values[i].begin(), values[i].end(), data.begin() + static_cast<long>(i * width));
    Parameter(group, name, -1, {static_cast<int>(width), static_cast<int>(values.size())}, data);
  }
  // `name`, `name`2, ... each holding at most 255 entries, as the C3D guide extends LABELS.
  template <typename T, typename Put>
  void Chunked(const std::string& name, const std::vector<T>& values, Put put) {
    for (std::size_t start = 0, k = 1; start < values.size() || k == 1; start += kMaxArray, ++k) {
      const std::size_t end = std::min(values.size(), start + kMaxArray);
      const std::vector<T> chunk(values.begin() + static_cast<long>(start),
                                 values.begin() + static_cast<long>(end));
      put(k == 1 ? name : name + std::to_string(k), chunk);
      if (end == values.size()) break;
    }
  }
  const std::vector<std::uint8_t>& bytes() const { return out_; }

 private:
  void Parameter(int group, const std::string& name, int type, const std::vector<int>& dims,
                 const std::vector<std::uint8_t>& data) {
    std::vector<std::uint8_t> body;
    body.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(type)));
    body.push_back(static_cast<std::uint8_t>(dims.size()));
    for (int d : dims) {
      if (d < 0 || d > static_cast<int>(kMaxArray)) Fail(name + ": array dimension above 255");
      body.push_back(static_cast<std::uint8_t>(d));
    }
    body.insert(body.end(), data.begin(), data.end());
    Record(name, group, body);
  }
  void Record(const std::string& name, int id, const std::vector<std::uint8_t>& body) {
    out_.push_back(static_cast<std::uint8_t>(name.size()));
    out_.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(id)));
    out_.insert(out_.end(), name.begin(), name.end());
    const std::size_t step = 2 + body.size() + 1;  // offset word, body, empty description
    if (step > 32767) Fail(name + ": parameter too large");
    std::uint8_t word[2];
    codec_.PutI16(static_cast<std::int16_t>(step), word);
    out_.insert(out_.end(), word, word + 2);
    out_.insert(out_.end(), body.begin(), body.end());
    out_.push_back(0);  // description length
  }

  internal::C3dCodec codec_;
  std::vector<std::uint8_t> out_;
};

double MaxAbs(const MatrixX& m) {
  double v = 0.0;
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (std::isfinite(m.data()[i])) v = std::max(v, std::fabs(m.data()[i]));
  return v;
}

}  // namespace

std::vector<std::uint8_t> EncodeC3d(const C3dData& data, const C3dWriteOptions& options) {
  const MarkerTrajectories& m = data.markers;
  m.CheckConsistent("EncodeC3d");
  const internal::C3dCodec codec(options.processor);
  const Eigen::Index frames = m.num_frames();
  const int points = m.num_markers();
  const C3dAnalog& a = data.analog;
  const int channels = a.num_channels();
  const int samples = channels > 0 ? options.analog_samples_per_frame : 0;
  if (points > 65535) Fail("more than 65535 points");
  if (channels > 65535 || static_cast<long long>(channels) * samples > 65535)
    Fail("more than 65535 analog samples per frame");
  if (channels > 0 && samples < 1) Fail("analog_samples_per_frame must be >= 1");
  if (a.values.cols() != channels || a.values.rows() != frames * samples)
    Fail("analog values must be (frames * samples per frame) x channels = " +
         std::to_string(frames * samples) + " x " + std::to_string(channels));
  if (static_cast<int>(a.units.size()) != channels && !a.units.empty())
    Fail("analog units must be empty or one per channel");
  const bool has_residuals = data.residuals.size() > 0;
  if (has_residuals && (data.residuals.rows() != frames || data.residuals.cols() != points))
    Fail("residuals must be frames x points or empty");
  const bool has_masks = data.camera_masks.size() > 0;
  if (has_masks && (data.camera_masks.rows() != frames || data.camera_masks.cols() != points))
    Fail("camera_masks must be frames x points or empty");
  if (m.positions.array().isInf().any()) Fail("positions hold an infinite value");
  const long long first = m.frame_numbers.size() > 0 ? m.frame_numbers[0] : 1;
  if (first < 1) Fail("the first frame number must be >= 1");
  const long long last = first + frames - 1;

  // Every real is stored in 32 bits (VAX F-floating for DEC, whose range is the narrowest).
  constexpr double kMaxReal = 1e37, kMinScale = 1e-30;
  auto check_real = [](double v, const std::string& what) {
    if (!(std::fabs(v) <= kMaxReal)) Fail(what + " is beyond the range of C3D reals");
  };
  if (!(m.rate >= kMinScale) || m.rate * std::max(samples, 1) > kMaxReal)
    Fail("the point rate (or the analog rate) is outside the range of C3D reals");
  const double from_metres = 1.0 / MetresPer(options.units);
  const double max_coordinate = MaxAbs(m.positions) * from_metres;
  check_real(max_coordinate, "a coordinate");
  // POINT:SCALE maps the largest coordinate to 32000; it must stay a normal non-zero real.
  const double magnitude =
      max_coordinate > 0.0 ? std::max(max_coordinate / 32000.0, kMinScale) : 0.1;
  const double scale = options.float_storage ? -magnitude : magnitude;
  check_real(MaxAbs(a.values), "an analog value");
  for (const ForcePlatform& fp : data.force_platforms) {
    check_real(fp.corners.cwiseAbs().maxCoeff() * from_metres, "a force platform corner");
    check_real(fp.origin.cwiseAbs().maxCoeff() * from_metres, "a force platform origin");
  }

  VectorX analog_scale = VectorX::Ones(channels);
  if (!options.float_storage) {
    for (int c = 0; c < channels; ++c) {
      if (!a.values.col(c).allFinite())
        Fail("analog channel '" + a.labels[c] + "' holds NaN or infinity (integer storage)");
      const double v = a.values.rows() > 0 ? a.values.col(c).cwiseAbs().maxCoeff() : 0.0;
      analog_scale[c] = v > 0.0 ? std::max(v / 32000.0, kMinScale) : 1.0;
    }
  } else if (options.processor == C3dProcessor::kDec && !a.values.allFinite()) {
    Fail("analog values hold NaN or infinity, which DEC reals cannot store");
  }

  // Parameter section.
  ParameterWriter pw(codec);
  enum { kPoint = 1, kAnalog = 2, kForcePlatform = 3, kTrial = 4 };
  pw.Group(kPoint, "POINT");
  pw.Integer(kPoint, "USED", points);
  pw.Real(kPoint, "SCALE", scale);
  pw.Real(kPoint, "RATE", m.rate);
  const std::size_t data_start_record = pw.bytes().size();
  pw.Integer(kPoint, "DATA_START", 0);  // patched below
  pw.Integer(kPoint, "FRAMES", static_cast<int>(std::min<long long>(frames, 65535)));
  for (const std::string& l : m.labels)
    if (l.empty() || l.size() > kMaxArray) Fail("marker label '" + l + "' is empty or too long");
  pw.Chunked("LABELS", m.labels, [&](const std::string& n, const std::vector<std::string>& v) {
    pw.Strings(kPoint, n, v);
  });
  pw.Strings(kPoint, "UNITS", {std::string(ToString(options.units))});
  if (!data.x_screen.empty()) pw.Strings(kPoint, "X_SCREEN", {data.x_screen});
  if (!data.y_screen.empty()) pw.Strings(kPoint, "Y_SCREEN", {data.y_screen});

  pw.Group(kAnalog, "ANALOG");
  pw.Integer(kAnalog, "USED", channels);
  pw.Chunked("LABELS", a.labels, [&](const std::string& n, const std::vector<std::string>& v) {
    pw.Strings(kAnalog, n, v);
  });
  const std::vector<double> scales(analog_scale.data(), analog_scale.data() + channels);
  pw.Chunked("SCALE", scales, [&](const std::string& n, const std::vector<double>& v) {
    pw.Reals(kAnalog, n, v, {static_cast<int>(v.size())});
  });
  pw.Chunked("OFFSET", std::vector<int>(channels, 0),
             [&](const std::string& n, const std::vector<int>& v) {
               pw.Integers(kAnalog, n, v, {static_cast<int>(v.size())});
             });
  if (!a.units.empty())
    pw.Chunked("UNITS", a.units, [&](const std::string& n, const std::vector<std::string>& v) {
      pw.Strings(kAnalog, n, v);
    });
  pw.Real(kAnalog, "GEN_SCALE", 1.0);
  pw.Real(kAnalog, "RATE", m.rate * samples);
  pw.Strings(kAnalog, "FORMAT", {"SIGNED"});

  const int plates = static_cast<int>(data.force_platforms.size());
  if (plates > 0) {
    if (plates > 255) Fail("more than 255 force platforms");
    std::size_t width = 1;
    for (const ForcePlatform& fp : data.force_platforms)
      width = std::max(width, fp.channels.size());
    std::vector<int> types, channel;
    std::vector<double> corners, origin;
    for (const ForcePlatform& fp : data.force_platforms) {
      types.push_back(fp.type);
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k) corners.push_back(fp.corners(k, c) * from_metres);
      for (int k = 0; k < 3; ++k) origin.push_back(fp.origin[k] * from_metres);
      for (std::size_t k = 0; k < width; ++k) {
        const int c = k < fp.channels.size() ? fp.channels[k] : -1;
        if (c >= channels) Fail("force platform channel " + std::to_string(c) + " out of range");
        channel.push_back(c + 1);
      }
    }
    pw.Group(kForcePlatform, "FORCE_PLATFORM");
    pw.Integer(kForcePlatform, "USED", plates);
    pw.Integers(kForcePlatform, "TYPE", types, {plates});
    pw.Reals(kForcePlatform, "CORNERS", corners, {3, 4, plates});
    pw.Reals(kForcePlatform, "ORIGIN", origin, {3, plates});
    pw.Integers(kForcePlatform, "CHANNEL", channel, {static_cast<int>(width), plates});
  }
  pw.Group(kTrial, "TRIAL");
  pw.Integers(kTrial, "ACTUAL_START_FIELD",
              {static_cast<int>(first & 0xffff), static_cast<int>(first >> 16)}, {2});
  pw.Integers(kTrial, "ACTUAL_END_FIELD",
              {static_cast<int>(last & 0xffff), static_cast<int>(last >> 16)}, {2});

  std::vector<std::uint8_t> params = pw.bytes();
  const std::size_t parameter_blocks = (4 + params.size() + 1 + kBlock - 1) / kBlock;
  if (parameter_blocks > 255) Fail("parameter section larger than 255 blocks");
  const std::size_t data_start = 2 + parameter_blocks;
  if (data_start > 32767) Fail("data start beyond block 32767");
  // DATA_START's value sits after its name ("DATA_START", 10 bytes), group bytes, offset word
  // and the type and dimension-count bytes.
  codec.PutI16(static_cast<std::int16_t>(data_start),
               params.data() + data_start_record + 2 + 10 + 2 + 2);

  const std::size_t word = options.float_storage ? 4 : 2;
  const std::size_t frame_bytes =
      (4 * static_cast<std::size_t>(points) + static_cast<std::size_t>(channels * samples)) * word;
  const std::size_t data_bytes = frame_bytes * static_cast<std::size_t>(frames);
  std::vector<std::uint8_t> out(
      (data_start - 1) * kBlock + (data_bytes + kBlock - 1) / kBlock * kBlock, 0);
  // Header block.
  out[0] = 2;
  out[1] = 0x50;
  codec.PutU16(static_cast<std::uint16_t>(points), &out[2]);
  codec.PutU16(static_cast<std::uint16_t>(channels * samples), &out[4]);
  codec.PutU16(static_cast<std::uint16_t>(std::min<long long>(first, 65535)), &out[6]);
  codec.PutU16(static_cast<std::uint16_t>(std::min<long long>(last, 65535)), &out[8]);
  codec.PutReal(scale, &out[12]);
  codec.PutU16(static_cast<std::uint16_t>(data_start), &out[16]);
  codec.PutU16(static_cast<std::uint16_t>(samples), &out[18]);
  codec.PutReal(m.rate, &out[20]);
  // Parameter section.
  out[kBlock + 0] = 1;
  out[kBlock + 1] = 0x50;
  out[kBlock + 2] = static_cast<std::uint8_t>(parameter_blocks);
  out[kBlock + 3] = static_cast<std::uint8_t>(options.processor);
  std::copy(params.begin(), params.end(), out.begin() + kBlock + 4);
  // Data.
  const double residual_unit = magnitude;
  auto put_value = [&](double v, std::uint8_t* p) {
    if (options.float_storage) {
      codec.PutReal(v, p);
    } else {
      const double r = std::nearbyint(v);
      if (!(r >= -32768.0 && r <= 32767.0)) Fail("a value does not fit a 16-bit integer");
      codec.PutI16(static_cast<std::int16_t>(r), p);
    }
  };
  for (Eigen::Index f = 0; f < frames; ++f) {
    std::uint8_t* q =
        out.data() + (data_start - 1) * kBlock + static_cast<std::size_t>(f) * frame_bytes;
    for (int j = 0; j < points; ++j, q += 4 * word) {
      if (m.IsMissing(static_cast<int>(f), j)) {
        for (int k = 0; k < 3; ++k) put_value(0.0, q + k * word);
        put_value(-1.0, q + 3 * word);
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const double v = m.positions(f, 3 * j + k) * from_metres;
        put_value(options.float_storage ? v : v / magnitude, q + k * word);
      }
      double residual = has_residuals ? data.residuals(f, j) * from_metres / residual_unit : 0.0;
      if (!std::isfinite(residual) || residual < 0.0) residual = 0.0;
      const int low = static_cast<int>(std::min(255.0, std::nearbyint(residual)));
      const int mask = has_masks ? (data.camera_masks(f, j) & 0x7f) : 0;
      put_value(static_cast<double>(mask << 8 | low), q + 3 * word);
    }
    for (int s = 0; s < samples; ++s)
      for (int c = 0; c < channels; ++c, q += word) {
        const double v = a.values(f * samples + s, c);
        put_value(options.float_storage ? v : v / analog_scale[c], q);
      }
  }
  return out;
}

void WriteC3d(const std::filesystem::path& path, const C3dData& data,
              const C3dWriteOptions& options) {
  const std::vector<std::uint8_t> bytes = EncodeC3d(data, options);
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace motid
