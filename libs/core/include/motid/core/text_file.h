// Reading a whole text file at an input boundary.
#pragma once

#include <filesystem>
#include <string>

namespace motid {

/// The whole of a file; motid::Error "<path>: cannot read <what>: <cause>" if it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path, const std::string& what);

}  // namespace motid
