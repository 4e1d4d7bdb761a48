#include "motid/core/file_extension.h"

#include <cctype>

namespace motid {

std::string LowerCaseExtension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace motid
