// Replacing files so that readers see either the old or the complete new contents. Private to
// motid_viz, which does not depend on motid_io.
#pragma once

#include <filesystem>
#include <string_view>

namespace motid::internal {

/// A fresh name for a temporary file in the folder of `path`: ".<stem>.tmp-<pid>-<n><extension>".
/// The extension is kept because video encoders choose the container by it.
std::filesystem::path TemporarySibling(const std::filesystem::path& path);

/// Renames `from` over `to` (same file system). On failure removes `from` and throws motid::Error
/// naming `to`.
void ReplaceFile(const std::filesystem::path& from, const std::filesystem::path& to);

/// Writes `bytes` to a temporary sibling of `path` and renames it over `path`. On failure the
/// temporary file is removed, `path` is untouched and motid::Error names `path`.
void WriteBytesAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace motid::internal
