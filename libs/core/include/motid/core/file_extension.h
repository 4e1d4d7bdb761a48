// The extension of a file name in lower case, by which the readers and writers choose a format.
#pragma once

#include <filesystem>
#include <string>

namespace motid {

/// ".trc" for "walk.TRC", "" for a name without an extension.
std::string LowerCaseExtension(const std::filesystem::path& path);

}  // namespace motid
