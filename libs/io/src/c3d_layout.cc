#include "c3d_layout.h"

#include <algorithm>

#include "motid/core/error.h"

namespace motid::internal {
namespace {

constexpr std::uint64_t kBlock = 512;

[[noreturn]] void Fail(const C3dLayoutSources& s, std::size_t offset, std::string_view field,
                       const std::string& message) {
  throw Error(s.name + ": byte " + std::to_string(offset) + ": " + std::string(field) + ": " +
              message);
}

std::string Range(const C3dFrameRange& r) {
  return std::to_string(r.first) + ".." + std::to_string(r.last);
}

// Where the data of a candidate layout end, or nothing when it cannot be read at all (data
// start inside the parameters or before block 2, or more bytes than the file holds).
struct Fit {
  bool possible = false;  // the data start is after the parameters and the frames fit
  bool exact = false;     // and the file ends in the last block of the data
};

Fit Check(const C3dLayoutSources& s, std::uint64_t points, std::uint64_t data_start,
          std::uint64_t frames) {
  Fit fit;
  if (data_start < 2) return fit;
  const std::uint64_t offset = (data_start - 1) * kBlock;
  if (offset < s.parameters_end || offset > s.file_size) return fit;
  const std::uint64_t frame_bytes = (4 * points + s.analog_words) * s.word;
  const std::uint64_t available = s.file_size - offset;
  if (frame_bytes > 0 ? frames > available / frame_bytes : frames > s.file_size) return fit;
  fit.possible = true;
  const std::uint64_t end = offset + frames * frame_bytes;
  fit.exact = s.file_size - end < kBlock;
  return fit;
}

void CheckRange(const C3dLayoutSources& s, const C3dFrameRange& r, std::string_view field) {
  if (r.last + 1 < r.first)
    Fail(s, r.offset, field,
         "frame " + std::to_string(r.last) + " is before the first frame " +
             std::to_string(r.first));
}

}  // namespace

C3dLayout ResolveC3dLayout(const C3dLayoutSources& s, std::vector<std::string>* warnings) {
  constexpr std::string_view kTrial = "TRIAL:ACTUAL_END_FIELD";
  CheckRange(s, s.header_frames, "last frame");
  if (s.trial_frames) CheckRange(s, *s.trial_frames, kTrial);

  // The sources that are read when nothing disagrees: the parameters, then the header.
  const C3dValue points = s.used.value_or(s.header_points);
  const C3dValue data_start = s.data_start.value_or(s.header_data_start);
  const C3dFrameRange frames = s.trial_frames.value_or(s.header_frames);
  // The header's 16-bit frame numbers saturate at 65535 in long files; TRIAL then holds them.
  const bool header_frames_saturated =
      s.header_frames.last == 65535 || frames.last > 65535 || frames.first > 65535;
  const bool points_differ = s.used && s.used->value != s.header_points.value;
  const bool start_differs = s.data_start && s.data_start->value != s.header_data_start.value;
  const bool frames_differ = s.trial_frames && !header_frames_saturated &&
                             (s.trial_frames->first != s.header_frames.first ||
                              s.trial_frames->last != s.header_frames.last);

  C3dLayout layout{points.value, data_start.value, frames.first, frames.last};
  if (!points_differ && !start_differs && !frames_differ) {
    if (data_start.value < 2)
      Fail(s, data_start.offset, "POINT:DATA_START",
           "data block " + std::to_string(data_start.value) + " (must be >= 2)");
    const std::uint64_t offset = (data_start.value - 1) * kBlock;
    if (offset < s.parameters_end)
      Fail(s, data_start.offset, "POINT:DATA_START",
           "data block " + std::to_string(data_start.value) + " starts at byte " +
               std::to_string(offset) + ", inside the parameter section (which ends at byte " +
               std::to_string(s.parameters_end) + ")");
    if (!Check(s, points.value, data_start.value, frames.frames()).possible) {
      const std::uint64_t frame_bytes = (4 * points.value + s.analog_words) * s.word;
      Fail(s, std::min<std::uint64_t>(offset, s.file_size), "frames",
           std::to_string(frames.frames()) + " frames of " + std::to_string(frame_bytes) +
               " bytes from byte " + std::to_string(offset) + " need more than the " +
               std::to_string(s.file_size) + " bytes of the file");
    }
  } else {
    // Try every combination of the sources that disagree.
    std::vector<C3dValue> point_options = {points};
    if (points_differ) point_options.push_back(s.header_points);
    std::vector<C3dValue> start_options = {data_start};
    if (start_differs) start_options.push_back(s.header_data_start);
    std::vector<C3dFrameRange> frame_options = {frames};
    if (frames_differ) frame_options.push_back(s.header_frames);
    struct Candidate {
      std::size_t p, d, f;
      Fit fit;
    };
    std::vector<Candidate> possible, exact;
    for (std::size_t p = 0; p < point_options.size(); ++p)
      for (std::size_t d = 0; d < start_options.size(); ++d)
        for (std::size_t f = 0; f < frame_options.size(); ++f) {
          const Fit fit =
              Check(s, point_options[p].value, start_options[d].value, frame_options[f].frames());
          if (fit.possible) possible.push_back({p, d, f, fit});
          if (fit.exact) exact.push_back({p, d, f, fit});
        }
    std::string disagreement;
    auto add = [&](const std::string& text) {
      disagreement += (disagreement.empty() ? "" : "; ") + text;
    };
    if (points_differ)
      add("POINT:USED is " + std::to_string(s.used->value) + ", the header says " +
          std::to_string(s.header_points.value) + " points");
    if (start_differs)
      add("POINT:DATA_START is block " + std::to_string(s.data_start->value) +
          ", the header says block " + std::to_string(s.header_data_start.value));
    if (frames_differ)
      add("TRIAL gives frames " + Range(*s.trial_frames) + ", the header " +
          Range(s.header_frames));
    const Candidate* chosen = nullptr;
    if (possible.size() == 1)
      chosen = &possible[0];
    else if (exact.size() == 1)
      chosen = &exact[0];
    if (chosen == nullptr) {
      Fail(s,
           points_differ   ? s.used->offset
           : start_differs ? s.data_start->offset
                           : frames.offset,
           "layout",
           disagreement + "; " +
               (exact.empty() && possible.empty()
                    ? std::string("no combination of them fits the ")
                    : std::string("more than one combination of them fits the ")) +
               std::to_string(s.file_size) + "-byte file");
    }
    layout.points = point_options[chosen->p].value;
    layout.data_start = start_options[chosen->d].value;
    layout.first_frame = frame_options[chosen->f].first;
    layout.last_frame = frame_options[chosen->f].last;
    std::string used;
    auto source = [&](bool differ, bool header, const std::string& what, const std::string& param,
                      const std::string& value) {
      if (!differ) return;
      used += (used.empty() ? "" : ", ") + value + " " + what + " from the " +
              (header ? std::string("header") : param);
    };
    source(points_differ, chosen->p == 1, "points", "POINT:USED", std::to_string(layout.points));
    source(start_differs, chosen->d == 1, "data start", "POINT:DATA_START",
           "block " + std::to_string(layout.data_start));
    source(frames_differ, chosen->f == 1, "frames", "TRIAL fields",
           Range(frame_options[chosen->f]));
    warnings->push_back(s.name + ": " + disagreement + "; read " + used +
                        ", the only layout that fits the " + std::to_string(s.file_size) +
                        "-byte file");
  }
  if (s.point_frames && layout.frames() <= 32767 && s.point_frames->value != layout.frames())
    warnings->push_back(s.name + ": POINT:FRAMES is " + std::to_string(s.point_frames->value) +
                        " but the file holds frames " + std::to_string(layout.first_frame) + ".." +
                        std::to_string(layout.last_frame) + " (" + std::to_string(layout.frames()) +
                        " frames); POINT:FRAMES is ignored");
  return layout;
}

}  // namespace motid::internal
