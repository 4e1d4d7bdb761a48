// Files around a URDF: reading the document, recognising URDF paths, and finding the folder of
// a ROS package for package:// URIs.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>
#include <system_error>

#include "motid/core/error.h"
#include "motid/model/urdf.h"
#include "urdf_internal.h"

namespace motid {
namespace internal {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> SplitSearchPath(const char* value) {
  std::vector<fs::path> out;
  if (value == nullptr) return out;
  const std::string s(value);
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = std::min(s.find(':', start), s.size());
    if (end > start) out.emplace_back(s.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool IsDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The <name> of a package.xml, or "" if it has none.
std::string PackageName(const fs::path& manifest) {
  std::ifstream in(manifest);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t a = text.find("<name>");
  const std::size_t b = a == std::string::npos ? a : text.find("</name>", a);
  if (b == std::string::npos) return "";
  std::string name = text.substr(a + 6, b - a - 6);
  name.erase(0, name.find_first_not_of(" \t\r\n"));
  name.erase(name.find_last_not_of(" \t\r\n") + 1);
  return name;
}

// Depth-first search below `dir` for a package folder named `package` (by its package.xml, or
// by its folder name when it has one), not descending into packages or hidden folders, as
// rospack crawls ROS_PACKAGE_PATH. `budget` bounds the folders visited.
std::optional<fs::path> CrawlForPackage(const fs::path& dir, const std::string& package, int depth,
                                        int* budget) {
  if (depth < 0 || --*budget < 0) return std::nullopt;
  if (IsFile(dir / "package.xml")) {
    if (dir.filename() == package || PackageName(dir / "package.xml") == package) return dir;
    return std::nullopt;  // another package: its subfolders are not packages
  }
  std::error_code ec;
  std::vector<fs::path> children;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    if (p.filename().string().rfind('.', 0) == 0) continue;
    if (IsDirectory(p)) children.push_back(p);
  }
  std::sort(children.begin(), children.end());
  for (const fs::path& c : children)
    if (std::optional<fs::path> found = CrawlForPackage(c, package, depth - 1, budget))
      return found;
  return std::nullopt;
}

// Offset of the first byte that does not belong to a well-formed UTF-8 sequence, or nullopt.
std::optional<std::size_t> FirstInvalidUtf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    if (c < 0x80)
      n = 0;
    else if (c >= 0xc2 && c <= 0xdf)
      n = 1;
    else if (c >= 0xe0 && c <= 0xef)
      n = 2;
    else if (c >= 0xf0 && c <= 0xf4)
      n = 3;
    else
      return i;
    if (n > 0 && i + n >= s.size()) return i;  // truncated at the end
    for (std::size_t k = 1; k <= n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return i;
    i += n + 1;
  }
  return std::nullopt;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::vector<std::string> PackageSearchPath(const UrdfOptions& options) {
  std::vector<std::string> dirs(options.package_paths.begin(), options.package_paths.end());
  if (options.use_ros_package_path)
    for (const char* variable : {"MOTID_PACKAGE_PATH", "ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"})
      for (const fs::path& d : SplitSearchPath(std::getenv(variable))) dirs.push_back(d.string());
  return dirs;
}

std::optional<std::string> FindPackageFolder(const std::string& package,
                                             const std::vector<std::string>& dirs) {
  for (const std::string& d : dirs) {
    const fs::path dir(d);
    if (!IsDirectory(dir)) continue;
    if (IsDirectory(dir / package)) return (dir / package).string();
    if (dir.filename() == package) return dir.string();
    if (IsDirectory(dir / "share" / package)) return (dir / "share" / package).string();
  }
  for (const std::string& d : dirs) {
    int budget = 20000;
    if (IsDirectory(d))
      if (std::optional<fs::path> found = CrawlForPackage(d, package, 6, &budget))
        return found->string();
  }
  return std::nullopt;
}

std::string ReadUrdfText(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  const std::string text = s.str();
  CheckUrdfText(text, path);
  return text;
}

void CheckUrdfText(const std::string& text, const std::string& display_name) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(display_name + ": the document is empty (a URDF file holds a <robot> element)");
  CheckXmlEncoding(text, display_name, "a URDF file");
}

void CheckXmlEncoding(const std::string& text, const std::string& display_name,
                      const std::string& kind) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos)
    throw Error(display_name + ": not a text file (byte " + std::to_string(nul) + " is 0x00); " +
                kind + " is XML text");
  // The XML parsers read UTF-8 sequences by their lead byte: a broken sequence (Latin-1 text,
  // a truncated file) would be read past.
  if (const std::optional<std::size_t> bad = FirstInvalidUtf8(text))
    throw Error(display_name + ": not UTF-8 text (byte " + std::to_string(*bad) + "); " + kind +
                " is XML text in UTF-8");
}

}  // namespace internal

bool IsUrdfPath(const std::string& path) {
  const std::string ext = internal::Lower(std::filesystem::path(path).extension().string());
  if (ext == ".urdf") return true;
  if (ext != ".xml") return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // The first element that is not a declaration, comment or doctype.
  for (std::size_t i = head.find('<'); i != std::string::npos; i = head.find('<', i + 1)) {
    if (i + 1 >= head.size()) return false;
    const char c = head[i + 1];
    if (head.compare(i, 4, "<!--") == 0) {
      i = head.find("-->", i);
      if (i == std::string::npos) return false;
      continue;
    }
    if (c == '?' || c == '!') continue;
    return head.compare(i + 1, 5, "robot") == 0 &&
           (i + 6 >= head.size() || !std::isalnum(static_cast<unsigned char>(head[i + 6])));
  }
  return false;
}

}  // namespace motid
