#include "motid/io/c3d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>

#include "c3d_binary.h"
#include "c3d_layout.h"
#include "motid/core/error.h"
#include "text_util.h"

namespace motid {
namespace {

constexpr std::size_t kBlock = 512;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Upper(std::string_view s) {
  std::string r(s);
  for (char& c : r)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return r;
}

std::string TrimStored(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && s[i] == ' ') ++i;
  return s.substr(i);
}

class Parser {
 public:
  Parser(std::span<const std::uint8_t> bytes, std::string_view name)
      : bytes_(bytes), name_(name), codec_(C3dProcessor::kIntel) {}

  C3dData Parse();

 private:
  [[noreturn]] void Fail(std::size_t offset, std::string_view field,
                         std::string_view message) const {
    std::string s = name_ + ": byte " + std::to_string(offset) + ": ";
    if (!field.empty()) {
      s += field;
      s += ": ";
    }
    s += message;
    throw Error(s);
  }
  [[noreturn]] void Fail(const C3dParameter& p, std::string_view message) const {
    Fail(p.offset, p.group + ":" + p.name, message);
  }

  void ParseParameters(std::size_t begin, std::size_t end);
  const C3dParameter* Find(std::string_view group, std::string_view name) const;
  // Non-negative integer value of a scalar parameter; 16-bit integers read as unsigned.
  std::optional<std::uint64_t> Count(std::string_view group, std::string_view name) const;
  std::optional<double> Real(std::string_view group, std::string_view name) const;
  // Entry `i` of `p`, which must be an integer in [lo, hi].
  int IntegerIn(const C3dParameter& p, std::size_t i, int lo, int hi) const;
  std::string String(std::string_view group, std::string_view name) const;
  // The arrays `base`, `base`2, `base`3, ... joined, as for LABELS and LABELS2.
  std::vector<double> Numbers(std::string_view group, std::string_view base) const;
  std::vector<std::string> Strings(std::string_view group, std::string_view base) const;

  void ReadPoints(C3dData* data, std::size_t data_offset, std::size_t frame_bytes,
                  Eigen::Index frames, int points, double scale, double to_metres) const;
  void ReadAnalog(C3dData* data, std::size_t data_offset, std::size_t frame_bytes,
                  Eigen::Index frames, int points, int channels, int samples) const;
  void ReadForcePlatforms(C3dData* data, double to_metres) const;
  // A warning when `labels` names (LABELS, LABELS2, ...) do not match `count` items.
  void WarnLabelCount(std::size_t labels, std::size_t count, std::string_view field,
                      std::string_view items, std::vector<std::string>* warnings) const;

  std::span<const std::uint8_t> bytes_;
  std::string name_;
  internal::C3dCodec codec_;
  std::vector<C3dParameter> params_;
  std::size_t records_end_ = 0;  // just past the last parameter record
};

void Parser::ParseParameters(std::size_t begin, std::size_t end) {
  std::map<int, std::string> groups;
  std::vector<int> group_ids;
  std::size_t pos = begin;
  while (pos + 2 <= end) {
    const int name_length = static_cast<std::int8_t>(bytes_[pos]);
    const int id = static_cast<std::int8_t>(bytes_[pos + 1]);
    if (name_length == 0 || id == 0) break;  // end of the parameter records
    const std::size_t length = static_cast<std::size_t>(std::abs(name_length));
    const std::size_t offset_at = pos + 2 + length;
    if (offset_at + 2 > end)
      Fail(pos, "parameters", "record runs past the end of the parameter section");
    const std::string stored_name =
        Upper(std::string(reinterpret_cast<const char*>(bytes_.data() + pos + 2), length));
    std::string record_name = stored_name;  // for messages
    if (id > 0) {
      // Name the group too when it came first, as it usually does.
      auto g = groups.find(id);
      if (g != groups.end()) record_name = g->second + ":" + stored_name;
    }
    const int step = codec_.I16(bytes_.data() + offset_at);
    // The offset counts from its own position; 0 marks the last record.
    std::size_t next = end;
    if (step != 0) {
      if (step < 2) Fail(offset_at, record_name, "offset to the next record points backwards");
      next = std::min(end, offset_at + static_cast<std::size_t>(step));
    }
    std::size_t p = offset_at + 2;
    auto need = [&](std::size_t n, std::string_view what) {
      if (p + n > next) Fail(p, record_name, "record too short for its " + std::string(what));
    };
    if (id < 0) {
      groups[-id] = stored_name;
    } else {
      C3dParameter param;
      param.name = stored_name;
      param.locked = name_length < 0;
      param.offset = pos;
      need(2, "type and dimension count");
      param.type = static_cast<std::int8_t>(bytes_[p]);
      const int ndims = bytes_[p + 1];
      p += 2;
      if (param.type != -1 && param.type != 1 && param.type != 2 && param.type != 4)
        Fail(pos, record_name,
             "data type " + std::to_string(param.type) +
                 " (expected -1 char, 1 byte, 2 integer or 4 real)");
      if (ndims > 7) Fail(pos, record_name, std::to_string(ndims) + " dimensions (at most 7)");
      need(static_cast<std::size_t>(ndims), "dimensions");
      std::size_t count = 1;
      for (int d = 0; d < ndims; ++d) {
        param.dimensions.push_back(bytes_[p + d]);
        count *= bytes_[p + d];
        // Bounded by the section size long before overflowing.
        if (count > end - begin) Fail(pos, record_name, "dimensions exceed the section size");
      }
      p += static_cast<std::size_t>(ndims);
      const std::size_t element = static_cast<std::size_t>(std::abs(param.type));
      need(count * element, "data");
      const std::uint8_t* data = bytes_.data() + p;
      if (param.type == -1) {
        const std::size_t width = ndims == 0 ? 1 : param.dimensions[0];
        const std::size_t n = width == 0 ? 0 : count / width;
        for (std::size_t i = 0; i < n; ++i)
          param.strings.push_back(
              TrimStored(std::string(reinterpret_cast<const char*>(data + i * width), width)));
      } else {
        param.numbers.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
          const std::uint8_t* q = data + i * element;
          param.numbers.push_back(param.type == 1   ? static_cast<double>(*q)
                                  : param.type == 2 ? static_cast<double>(codec_.I16(q))
                                                    : codec_.Real(q));
        }
      }
      p += count * element;
      if (p < next) {
        const std::size_t dlen = std::min<std::size_t>(bytes_[p], next - p - 1);
        param.description =
            TrimStored(std::string(reinterpret_cast<const char*>(bytes_.data() + p + 1), dlen));
        p += 1 + dlen;
      }
      params_.push_back(std::move(param));
      group_ids.push_back(id);
    }
    records_end_ = std::max(records_end_, step == 0 ? std::min(p, end) : next);
    if (step == 0) break;
    pos = next;
  }
  for (std::size_t i = 0; i < params_.size(); ++i) {
    auto it = groups.find(group_ids[i]);
    params_[i].group = it != groups.end() ? it->second : "GROUP" + std::to_string(group_ids[i]);
  }
}

const C3dParameter* Parser::Find(std::string_view group, std::string_view name) const {
  for (const C3dParameter& p : params_)
    if (p.group == group && p.name == name) return &p;
  return nullptr;
}

std::optional<std::uint64_t> Parser::Count(std::string_view group, std::string_view name) const {
  const C3dParameter* p = Find(group, name);
  if (!p) return std::nullopt;
  if (p->numbers.empty()) Fail(*p, "expected a number");
  double v = p->numbers[0];
  if (p->type == 2 && v < 0) v += 65536.0;  // counts above 32767 stored in a signed word
  if (!(v >= 0.0) || v > 4294967295.0 || v != std::floor(v))
    Fail(*p, "expected a non-negative integer, got " + internal::FormatShortest(v));
  return static_cast<std::uint64_t>(v);
}

int Parser::IntegerIn(const C3dParameter& p, std::size_t i, int lo, int hi) const {
  const double v = i < p.numbers.size() ? p.numbers[i] : std::nan("");
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    Fail(p, "entry " + std::to_string(i + 1) + " must be an integer in [" + std::to_string(lo) +
                ", " + std::to_string(hi) + "], got " + internal::FormatShortest(v));
  return static_cast<int>(v);
}

std::optional<double> Parser::Real(std::string_view group, std::string_view name) const {
  const C3dParameter* p = Find(group, name);
  if (!p) return std::nullopt;
  if (p->numbers.empty()) Fail(*p, "expected a number");
  return p->numbers[0];
}

std::string Parser::String(std::string_view group, std::string_view name) const {
  const C3dParameter* p = Find(group, name);
  if (!p || p->strings.empty()) return {};
  return p->strings[0];
}

std::vector<double> Parser::Numbers(std::string_view group, std::string_view base) const {
  std::vector<double> all;
  for (int k = 1;; ++k) {
    const std::string name = k == 1 ? std::string(base) : std::string(base) + std::to_string(k);
    const C3dParameter* p = Find(group, name);
    if (!p) return all;
    all.insert(all.end(), p->numbers.begin(), p->numbers.end());
  }
}

std::vector<std::string> Parser::Strings(std::string_view group, std::string_view base) const {
  std::vector<std::string> all;
  for (int k = 1;; ++k) {
    const std::string name = k == 1 ? std::string(base) : std::string(base) + std::to_string(k);
    const C3dParameter* p = Find(group, name);
    if (!p) return all;
    all.insert(all.end(), p->strings.begin(), p->strings.end());
  }
}

void Parser::ReadPoints(C3dData* data, std::size_t data_offset, std::size_t frame_bytes,
                        Eigen::Index frames, int points, double scale, double to_metres) const {
  const bool real = scale < 0.0;
  const double coordinate_scale = real ? 1.0 : scale;
  const double residual_scale = std::fabs(scale);
  const std::size_t word = real ? 4 : 2;
  data->markers.positions.resize(frames, 3 * static_cast<Eigen::Index>(points));
  data->residuals.resize(frames, points);
  data->camera_masks.resize(frames, points);
  for (Eigen::Index f = 0; f < frames; ++f) {
    const std::uint8_t* frame =
        bytes_.data() + data_offset + static_cast<std::size_t>(f) * frame_bytes;
    for (int j = 0; j < points; ++j) {
      const std::uint8_t* q = frame + static_cast<std::size_t>(j) * 4 * word;
      double xyz[3];
      double w = 0.0;
      for (int k = 0; k < 3; ++k)
        xyz[k] = real ? codec_.Real(q + k * word) : static_cast<double>(codec_.I16(q + k * word));
      w = real ? codec_.Real(q + 3 * word) : static_cast<double>(codec_.I16(q + 3 * word));
      // The fourth word, as a signed integer, holds the camera mask (high byte) and the
      // residual in units of |POINT:SCALE| (low byte); negative means no valid point.
      const bool finite = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
      const bool zero = xyz[0] == 0.0 && xyz[1] == 0.0 && xyz[2] == 0.0;
      const bool valid = finite && !zero && std::isfinite(w) && w >= 0.0;
      if (!valid) {
        data->markers.positions.row(f).segment<3>(3 * j).setConstant(kNaN);
        data->residuals(f, j) = kNaN;
        data->camera_masks(f, j) = 0;
        continue;
      }
      const int bits = static_cast<int>(std::min(w, 32767.0));
      for (int k = 0; k < 3; ++k)
        data->markers.positions(f, 3 * j + k) = xyz[k] * coordinate_scale * to_metres;
      data->residuals(f, j) = static_cast<double>(bits & 0xff) * residual_scale * to_metres;
      data->camera_masks(f, j) = static_cast<std::uint8_t>((bits >> 8) & 0x7f);
    }
  }
}

void Parser::ReadAnalog(C3dData* data, std::size_t data_offset, std::size_t frame_bytes,
                        Eigen::Index frames, int points, int channels, int samples) const {
  C3dAnalog& a = data->analog;
  const bool real = data->float_storage;
  const std::size_t word = real ? 4 : 2;
  const bool unsigned_format = Upper(String("ANALOG", "FORMAT")) == "UNSIGNED";
  auto per_channel = [&](std::string_view base, double fallback, VectorX* out) {
    const std::vector<double> v = Numbers("ANALOG", base);
    if (v.empty() && !Find("ANALOG", base)) {
      out->setConstant(channels, fallback);
      return;
    }
    if (static_cast<int>(v.size()) < channels)
      Fail(Find("ANALOG", base)->offset, "ANALOG:" + std::string(base),
           std::to_string(v.size()) + " values for " + std::to_string(channels) + " channels");
    *out = Eigen::Map<const VectorX>(v.data(), channels);
  };
  per_channel("SCALE", 1.0, &a.scale);
  per_channel("OFFSET", 0.0, &a.offset);
  if (unsigned_format)
    for (int c = 0; c < channels; ++c)
      if (a.offset[c] < 0) a.offset[c] += 65536.0;
  const std::optional<double> gen = Real("ANALOG", "GEN_SCALE");
  a.gen_scale = gen.value_or(1.0);
  if (!std::isfinite(a.gen_scale)) Fail(*Find("ANALOG", "GEN_SCALE"), "must be finite");
  for (int c = 0; c < channels; ++c)
    if (!std::isfinite(a.scale[c]) || !std::isfinite(a.offset[c]))
      Fail(*Find("ANALOG", std::isfinite(a.scale[c]) ? "OFFSET" : "SCALE"),
           "channel " + std::to_string(c + 1) + " has a non-finite value");
  const VectorX factor = a.scale * a.gen_scale;
  a.values.resize(frames * samples, channels);
  const std::size_t point_bytes = static_cast<std::size_t>(points) * 4 * word;
  for (Eigen::Index f = 0; f < frames; ++f) {
    const std::uint8_t* q =
        bytes_.data() + data_offset + static_cast<std::size_t>(f) * frame_bytes + point_bytes;
    for (int s = 0; s < samples; ++s) {
      for (int c = 0; c < channels; ++c, q += word) {
        const double raw = real ? codec_.Real(q)
                                : (unsigned_format ? static_cast<double>(codec_.U16(q))
                                                   : static_cast<double>(codec_.I16(q)));
        a.values(f * samples + s, c) = (raw - a.offset[c]) * factor[c];
      }
    }
  }
}

void Parser::WarnLabelCount(std::size_t labels, std::size_t count, std::string_view field,
                            std::string_view items, std::vector<std::string>* warnings) const {
  if (labels == count || count == 0) return;
  const std::string n = std::to_string(labels), c = std::to_string(count);
  warnings->push_back(name_ + ": " + std::string(field) + " has " + n + " labels for " + c + " " +
                      std::string(items) + "; " +
                      (labels > count
                           ? "the last " + std::to_string(labels - count) + " labels are ignored"
                           : std::string(items) + " " + std::to_string(labels + 1) + ".." + c +
                                 " are named by number"));
}

void Parser::ReadForcePlatforms(C3dData* data, double to_metres) const {
  const std::optional<std::uint64_t> used = Count("FORCE_PLATFORM", "USED");
  if (!used || *used == 0) return;
  const C3dParameter* used_param = Find("FORCE_PLATFORM", "USED");
  if (*used > 255) Fail(*used_param, "more than 255 force platforms");
  const std::size_t n = *used;
  auto numbers = [&](std::string_view name, std::size_t per_platform) -> const C3dParameter* {
    const C3dParameter* p = Find("FORCE_PLATFORM", name);
    if (!p) return nullptr;
    if (p->numbers.size() < per_platform * n)
      Fail(*p, std::to_string(p->numbers.size()) + " values, expected " +
                   std::to_string(per_platform) + " for each of " + std::to_string(n) +
                   " platforms");
    return p;
  };
  const C3dParameter* type = numbers("TYPE", 1);
  const C3dParameter* corners = numbers("CORNERS", 12);
  const C3dParameter* origin = numbers("ORIGIN", 3);
  const C3dParameter* channel = Find("FORCE_PLATFORM", "CHANNEL");
  std::size_t per_plate_channels = 0;
  if (channel) {
    per_plate_channels = channel->dimensions.empty() ? 1 : channel->dimensions[0];
    if (per_plate_channels == 0 || channel->numbers.size() < per_plate_channels * n)
      Fail(*channel, "expected channels for " + std::to_string(n) + " platforms");
  }
  const C3dParameter* cal = Find("FORCE_PLATFORM", "CAL_MATRIX");
  const int channels = data->analog.num_channels();
  for (std::size_t i = 0; i < n; ++i) {
    ForcePlatform fp;
    if (type) fp.type = IntegerIn(*type, i, -32768, 32767);
    if (corners)
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k)
          fp.corners(k, c) = corners->numbers[12 * i + 3 * c + k] * to_metres;
    if (origin)
      for (int k = 0; k < 3; ++k) fp.origin[k] = origin->numbers[3 * i + k] * to_metres;
    for (std::size_t k = 0; k < per_plate_channels; ++k) {
      const int c = IntegerIn(*channel, per_plate_channels * i + k, -32768, 65535);
      if (c == 0) {
        fp.channels.push_back(-1);
        continue;
      }
      if (c < 1 || c > channels)
        Fail(*channel, "platform " + std::to_string(i + 1) + " uses analog channel " +
                           std::to_string(c) + " but ANALOG:USED is " + std::to_string(channels));
      fp.channels.push_back(c - 1);
    }
    if (cal && cal->dimensions.size() >= 2) {
      const std::size_t rows = cal->dimensions[0], cols = cal->dimensions[1];
      if (cal->numbers.size() >= rows * cols * (i + 1)) {
        fp.calibration.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
        for (std::size_t c = 0; c < cols; ++c)
          for (std::size_t r = 0; r < rows; ++r)
            fp.calibration(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
                cal->numbers[rows * cols * i + rows * c + r];
      }
    }
    data->force_platforms.push_back(std::move(fp));
  }
}

C3dData Parser::Parse() {
  const std::size_t size = bytes_.size();
  if (size < kBlock)
    Fail(0, "header", "file has " + std::to_string(size) + " bytes, less than the 512-byte header");
  if (bytes_[1] != 0x50) {
    char hex[8];
    std::snprintf(hex, sizeof(hex), "0x%02x", bytes_[1]);
    Fail(1, "key", std::string("not a C3D file: key byte is ") + hex + ", expected 0x50");
  }
  const std::size_t parameter_block = bytes_[0];
  const std::size_t parameter_start = (parameter_block - 1) * kBlock;
  if (parameter_block < 2 || parameter_start + 4 > size)
    Fail(0, "parameter block",
         "parameter section at block " + std::to_string(parameter_block) +
             " is not inside the file (" + std::to_string(size) + " bytes)");
  const int processor = bytes_[parameter_start + 3];
  if (processor != 84 && processor != 85 && processor != 86)
    Fail(parameter_start + 3, "processor type",
         std::to_string(processor) + ", expected 84 (Intel), 85 (DEC) or 86 (MIPS)");
  C3dData data;
  data.processor = static_cast<C3dProcessor>(processor);
  codec_ = internal::C3dCodec(data.processor);
  const std::size_t blocks = std::max<std::size_t>(bytes_[parameter_start + 2], 1);
  ParseParameters(parameter_start + 4, std::min(size, parameter_start + blocks * kBlock));

  const std::uint8_t* h = bytes_.data();
  const std::uint64_t header_points = codec_.U16(h + 2);
  const std::uint64_t analog_words = codec_.U16(h + 4);
  std::uint64_t first_frame = codec_.U16(h + 6);
  std::uint64_t last_frame = codec_.U16(h + 8);
  const double header_scale = codec_.Real(h + 12);
  const std::uint64_t header_data_start = codec_.U16(h + 16);
  const double header_rate = codec_.Real(h + 20);

  // Storage.
  const std::optional<double> scale_param = Real("POINT", "SCALE");
  const double scale = scale_param.value_or(header_scale);
  const std::size_t scale_at = scale_param ? Find("POINT", "SCALE")->offset : 12;
  if (!std::isfinite(scale) || scale == 0.0)
    Fail(scale_at, "POINT:SCALE",
         "must be finite and non-zero, got " + internal::FormatShortest(scale));
  data.point_scale = scale;
  data.float_storage = scale < 0.0;
  const std::optional<double> rate_param = Real("POINT", "RATE");
  const double rate = rate_param.value_or(header_rate);
  if (!std::isfinite(rate) || !(rate > 0.0))
    Fail(rate_param ? Find("POINT", "RATE")->offset : 20, "POINT:RATE",
         "must be positive and finite, got " + internal::FormatShortest(rate));

  // Layout: point count, data start and frames from the header and the parameters.
  internal::C3dLayoutSources sources;
  sources.name = name_;
  sources.file_size = size;
  sources.parameters_end = records_end_;
  sources.word = data.float_storage ? 4 : 2;
  sources.analog_words = analog_words;
  sources.header_points = {header_points, 2};
  if (const std::optional<std::uint64_t> used = Count("POINT", "USED")) {
    if (*used > 65535) Fail(Find("POINT", "USED")->offset, "POINT:USED", "more than 65535 points");
    sources.used = internal::C3dValue{*used, Find("POINT", "USED")->offset};
  }
  sources.header_data_start = {header_data_start, 16};
  if (const std::optional<std::uint64_t> start = Count("POINT", "DATA_START"); start && *start > 0)
    sources.data_start = internal::C3dValue{*start, Find("POINT", "DATA_START")->offset};
  sources.header_frames = {first_frame == 0 ? 1 : first_frame, last_frame, 8};
  // Frames: 16-bit header counts, or the 32-bit TRIAL fields that replace them in long files.
  const C3dParameter* start_field = Find("TRIAL", "ACTUAL_START_FIELD");
  const C3dParameter* end_field = Find("TRIAL", "ACTUAL_END_FIELD");
  if (start_field && end_field && start_field->numbers.size() >= 2 &&
      end_field->numbers.size() >= 2) {
    // Two 16-bit words, low first, each stored as a signed integer.
    auto field = [&](const C3dParameter& p) {
      auto word = [&](std::size_t i) {
        const int v = IntegerIn(p, i, -32768, 65535);
        return static_cast<std::uint64_t>(v < 0 ? v + 65536 : v);
      };
      return word(0) | word(1) << 16;
    };
    const std::uint64_t first = field(*start_field);
    sources.trial_frames =
        internal::C3dFrameRange{first == 0 ? 1 : first, field(*end_field), end_field->offset};
  }
  if (const std::optional<std::uint64_t> f = Count("POINT", "FRAMES"))
    sources.point_frames = internal::C3dValue{*f, Find("POINT", "FRAMES")->offset};

  // Analog layout.
  std::uint64_t channels = Count("ANALOG", "USED").value_or(0);
  if (channels > 65535) Fail(Find("ANALOG", "USED")->offset, "ANALOG:USED", "too many channels");
  std::uint64_t samples = 0;
  if (channels > 0) {
    if (analog_words % channels != 0)
      Fail(4, "analog words per frame",
           std::to_string(analog_words) +
               " is not a multiple of ANALOG:USED = " + std::to_string(channels));
    samples = analog_words / channels;
  } else if (analog_words > 0) {
    Fail(4, "analog words per frame",
         std::to_string(analog_words) + " analog words per frame but ANALOG:USED is 0 or absent");
  }

  // Every count is checked against the bytes present before anything is sized.
  const internal::C3dLayout layout = internal::ResolveC3dLayout(sources, &data.warnings);
  const std::uint64_t points = layout.points;
  first_frame = layout.first_frame;
  last_frame = layout.last_frame;
  const std::uint64_t frames = layout.frames();
  const std::uint64_t data_offset = (layout.data_start - 1) * kBlock;
  const std::uint64_t frame_bytes = (4 * points + analog_words) * sources.word;

  if (last_frame > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    Fail(8, "last frame", "frame numbers exceed the supported range");

  // Units and labels.
  const std::string units = String("POINT", "UNITS");
  LengthUnit unit = LengthUnit::kMillimetre;
  if (!internal::IsBlank(units)) {
    const std::optional<LengthUnit> u = ParseLengthUnit(units);
    if (!u)
      Fail(Find("POINT", "UNITS")->offset, "POINT:UNITS",
           "unknown length unit '" + units + "' (expected m, cm or mm)");
    unit = *u;
  }
  const double to_metres = MetresPer(unit);
  MarkerTrajectories& m = data.markers;
  m.source_units = unit;
  m.rate = rate;
  m.labels = Strings("POINT", "LABELS");
  WarnLabelCount(m.labels.size(), points, "POINT:LABELS", "points", &data.warnings);
  m.labels.resize(points);
  for (std::size_t j = 0; j < points; ++j)
    if (m.labels[j].empty()) m.labels[j] = "POINT" + std::to_string(j + 1);
  const Eigen::Index nf = static_cast<Eigen::Index>(frames);
  m.time.resize(nf);
  m.frame_numbers.resize(nf);
  for (Eigen::Index i = 0; i < nf; ++i) {
    m.frame_numbers[i] = static_cast<int>(first_frame + static_cast<std::uint64_t>(i));
    m.time[i] = static_cast<double>(first_frame - 1 + static_cast<std::uint64_t>(i)) / rate;
  }
  data.x_screen = String("POINT", "X_SCREEN");
  data.y_screen = String("POINT", "Y_SCREEN");
  ReadPoints(&data, data_offset, frame_bytes, nf, static_cast<int>(points), scale, to_metres);

  C3dAnalog& a = data.analog;
  a.samples_per_frame = static_cast<int>(samples);
  a.labels = Strings("ANALOG", "LABELS");
  WarnLabelCount(a.labels.size(), channels, "ANALOG:LABELS", "channels", &data.warnings);
  a.labels.resize(channels);
  for (std::size_t c = 0; c < channels; ++c)
    if (a.labels[c].empty()) a.labels[c] = "ANALOG" + std::to_string(c + 1);
  a.units = Strings("ANALOG", "UNITS");
  a.units.resize(channels);
  const std::optional<double> analog_rate = Real("ANALOG", "RATE");
  a.rate = analog_rate.value_or(rate * static_cast<double>(samples));
  if (channels > 0 && (!std::isfinite(a.rate) || !(a.rate > 0.0)))
    Fail(analog_rate ? Find("ANALOG", "RATE")->offset : 0, "ANALOG:RATE",
         "must be positive and finite, got " + internal::FormatShortest(a.rate));
  a.start_time = static_cast<double>(first_frame - 1) / rate;
  ReadAnalog(&data, data_offset, frame_bytes, nf, static_cast<int>(points),
             static_cast<int>(channels), static_cast<int>(samples));
  ReadForcePlatforms(&data, to_metres);
  data.parameters = std::move(params_);
  return data;
}

}  // namespace

int C3dAnalog::Find(std::string_view label) const {
  for (int i = 0; i < num_channels(); ++i)
    if (labels[i] == label) return i;
  return -1;
}

const C3dParameter* C3dData::FindParameter(std::string_view group, std::string_view name) const {
  const std::string g = Upper(group), n = Upper(name);
  for (const C3dParameter& p : parameters)
    if (p.group == g && p.name == n) return &p;
  return nullptr;
}

C3dData ReadC3d(std::span<const std::uint8_t> bytes, std::string_view name) {
  return Parser(bytes, name).Parse();
}

C3dData ReadC3d(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = internal::ReadFileBytes(path);
  return ReadC3d(bytes, internal::DisplayName(path));
}

}  // namespace motid
