// Writing a file so that readers see either the old contents or the complete new contents.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace motid {

/// Writes `contents` to a new temporary file in the folder of `path`, flushes it to disk and
/// renames it over `path`. On failure the temporary file is removed, `path` is left untouched
/// and motid::Error is thrown naming `path` and the cause.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// As above, with the contents produced by `write` into a memory stream. An exception thrown by
/// `write` propagates and leaves `path` untouched.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

}  // namespace motid
