// Where the frames of a C3D file are and how large they are, decided from the header and the
// parameter section when the two disagree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace motid::internal {

/// A count or block number as one source gives it, with the byte offset of the source (for
/// messages).
struct C3dValue {
  std::uint64_t value = 0;
  std::size_t offset = 0;
};

/// First and last frame number as one source gives them.
struct C3dFrameRange {
  std::uint64_t first = 1;
  std::uint64_t last = 0;
  std::size_t offset = 0;
  std::uint64_t frames() const { return last + 1 >= first ? last + 1 - first : 0; }
};

/// What the header and the parameter section say about the data layout.
struct C3dLayoutSources {
  std::string name;                           ///< file name for messages
  std::uint64_t file_size = 0;                ///< bytes
  std::uint64_t parameters_end = 0;           ///< byte offset just past the last parameter record
  std::uint64_t word = 4;                     ///< bytes per stored number (2 integer, 4 float)
  std::uint64_t analog_words = 0;             ///< analog numbers per frame (header word 3)
  C3dValue header_points;                     ///< header word 2
  std::optional<C3dValue> used;               ///< POINT:USED
  C3dValue header_data_start;                 ///< header word 9 (1-based block)
  std::optional<C3dValue> data_start;         ///< POINT:DATA_START when present and non-zero
  C3dFrameRange header_frames;                ///< header words 4 and 5 (16 bit)
  std::optional<C3dFrameRange> trial_frames;  ///< TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD
  std::optional<C3dValue> point_frames;       ///< POINT:FRAMES (a 16-bit count, advisory)
};

/// The layout used to read the data.
struct C3dLayout {
  std::uint64_t points = 0;
  std::uint64_t data_start = 0;  ///< 1-based block
  std::uint64_t first_frame = 1;
  std::uint64_t last_frame = 0;
  std::uint64_t frames() const { return last_frame + 1 - first_frame; }
};

/// Decides the layout. Where header and parameters agree, that layout must fit in the file.
/// Where they disagree, every combination of the disagreeing sources is tried, and the one
/// whose data end in the file's last 512-byte block (as C3D writers pad the data to whole
/// blocks) wins, with a line in `warnings` saying which source was used; when no combination
/// or more than one fits that way the file is rejected. A data start inside the parameter
/// records is never used. A POINT:FRAMES that disagrees only adds a warning.
/// @throws motid::Error "name: byte N: field: message".
C3dLayout ResolveC3dLayout(const C3dLayoutSources& sources, std::vector<std::string>* warnings);

}  // namespace motid::internal
