// Writing a file so that readers see either the old contents or the complete new contents: the
// one atomic writer of motid (readers, plots, pictures, video, URDF, the command's reports).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace motid {

/// Writes `contents` to a new temporary file in the folder of `path` (TemporarySibling), flushes it
/// to disk and renames it over `path`. On failure the temporary file is removed, `path` is left
/// untouched and a ComputationError (a motid::Error of the tier kComputationFailed) is thrown
/// naming `path` and the cause; a `path` without a file name is a plain motid::Error.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// As above, with the contents produced by `write` into a memory stream. An exception thrown by
/// `write` propagates and leaves `path` untouched.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

/// A fresh name for a temporary file in the folder of `path`: ".<stem>.tmp-<pid>-<n><extension>".
/// The extension is kept because some writers (video encoders) choose the format by it.
std::filesystem::path TemporarySibling(const std::filesystem::path& path);

/// Renames `from` over `to` (same file system). On failure removes `from` and throws
/// ComputationError naming `to`.
void ReplaceFile(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace motid
