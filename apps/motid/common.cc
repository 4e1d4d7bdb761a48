#include "common.h"

#include "motid/model/urdf.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/model/builders.h"

namespace motid::app {

namespace {

std::string_view Trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// Parses a whole decimal integer in [lo, hi]; false on anything else.
template <typename Int>
bool ParseInteger(std::string_view text, Int lo, Int hi, Int* value) {
  Int v{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi) return false;
  *value = v;
  return true;
}

[[noreturn]] void ThrowSystemError(const std::string& what, int error) {
  throw std::runtime_error(what + ": " + std::strerror(error));
}

}  // namespace

void AddCommonOptions(CLI::App* command, CommonOptions* options) {
  command
      ->add_option("config", options->config_path,
                   "YAML config file; options given on the command line take precedence")
      ->type_name("CONFIG.yaml");
  command->add_option("--out", options->out_dir, "write the results into this folder")
      ->type_name("DIR");
}

void Progress(std::string_view subcommand, std::string_view message) {
  std::cerr << "motid " << subcommand << ": " << message << '\n';
}

double ParseNumber(std::string_view text, std::string_view what) {
  const std::string_view t = Trim(text);
  std::string_view digits = t;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
    throw Error(std::string(what) + ": '" + std::string(t) + "' is not a number");
  if (ec == std::errc::result_out_of_range)
    throw Error(std::string(what) + ": '" + std::string(t) + "' is out of the range of a double");
  if (!std::isfinite(value))
    throw Error(std::string(what) + ": '" + std::string(t) + "' is not a finite number");
  return value;
}

VectorX ParseNumberList(std::string_view text, std::string_view what) {
  std::vector<double> values;
  if (!Trim(text).empty()) {
    std::size_t start = 0;
    for (int item = 0;; ++item) {
      const std::size_t comma = text.find(',', start);
      const std::string_view part = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      values.push_back(ParseNumber(part, std::string(what) + " item " + std::to_string(item + 1)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  }
  return Eigen::Map<const VectorX>(values.data(), static_cast<Eigen::Index>(values.size()));
}

void CheckSize(const VectorX& values, int expected, std::string_view what,
               std::string_view reason) {
  if (values.size() == expected) return;
  throw Error(std::string(what) + ": expected " + std::to_string(expected) + " values (" +
              std::string(reason) + "), got " + std::to_string(values.size()));
}

Model MakeBuiltinModel(std::string_view spec, std::string_view what) {
  // Bounds keep a typo from allocating gigabytes; they are far beyond any useful built-in model.
  constexpr int kMaxLinks = 100000;
  const auto bad = [&](const std::string& why) {
    return Error(std::string(what) + ": " + why + " (expected " + std::string(kModelSpecHelp) +
                 ")");
  };
  if (spec == "spherical5") return MakeSpherical5Arm();
  if (spec == "humanoid") return MakeHumanoid();
  if (spec.starts_with("serial")) {
    int n = 0;
    if (!ParseInteger(spec.substr(6), 1, kMaxLinks, &n))
      throw bad("'" + std::string(spec) + "': N of serialN must be an integer in [1, " +
                std::to_string(kMaxLinks) + "]");
    return MakeSerialRevoluteChain(n);
  }
  if (spec.starts_with("random:")) {
    const std::string_view rest = spec.substr(7);
    const std::size_t colon = rest.find(':');
    int n = 0;
    std::uint64_t seed = 0;
    if (colon == std::string_view::npos || !ParseInteger(rest.substr(0, colon), 1, kMaxLinks, &n) ||
        !ParseInteger(rest.substr(colon + 1), std::uint64_t{0},
                      std::numeric_limits<std::uint64_t>::max(), &seed))
      throw bad("'" + std::string(spec) + "': random:N:SEED needs an integer N in [1, " +
                std::to_string(kMaxLinks) + "] and an unsigned integer SEED");
    return MakeRandomTree(n, seed);
  }
  throw bad("unknown model '" + std::string(spec) + "'");
}

// ---- ConfigFile ----

ConfigFile ConfigFile::Load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read config file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw Error(path + ":" + std::to_string(root.Mark().line + 1) +
                ": the top level must be a mapping of keys to values");
  return ConfigFile(path, root);
}

std::string ConfigFile::Where(const YAML::Node& node, std::string_view key_path) const {
  std::string where = path_;
  if (node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  if (!key_path.empty()) where += ": " + std::string(key_path);
  return where;
}

void ConfigFile::CheckKeys(const YAML::Node& node, std::string_view key_path,
                           std::initializer_list<std::string_view> allowed) const {
  for (const auto& entry : node) {
    const YAML::Node& key = entry.first;
    const std::string name = key.IsScalar() ? key.Scalar() : std::string("<non-scalar key>");
    bool known = false;
    for (std::string_view a : allowed) known = known || name == a;
    if (known) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    const std::string full = key_path.empty() ? name : std::string(key_path) + "." + name;
    throw Error(Where(key, "") + ": unknown key '" + full + "' (allowed: " + list + ")");
  }
}

bool ConfigFile::Has(std::string_view key) const {
  return static_cast<bool>(root_[std::string(key)]);
}

YAML::Node ConfigFile::Get(std::string_view key) const {
  const YAML::Node node = root_[std::string(key)];
  if (!node) throw Error(path_ + ": missing key '" + std::string(key) + "'");
  return node;
}

std::string ConfigFile::GetString(std::string_view key) const {
  const YAML::Node node = Get(key);
  if (!node.IsScalar()) throw Error(Where(node, key) + ": expected a single value");
  return node.Scalar();
}

VectorX ConfigFile::GetNumberList(std::string_view key) const {
  const YAML::Node node = Get(key);
  if (!node.IsSequence())
    throw Error(Where(node, key) + ": expected a list of numbers, e.g. [0.1, 0.2]");
  VectorX values(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string what = Where(item, std::string(key) + "[" + std::to_string(i) + "]");
    if (!item.IsScalar()) throw Error(what + ": expected a number");
    values[static_cast<Eigen::Index>(i)] = ParseNumber(item.Scalar(), what);
  }
  return values;
}

// ---- results ----

void PrepareOutputDirectory(const std::filesystem::path& dir, std::string_view what) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw Error(std::string(what) + ": '" + dir.string() + "' exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + dir.string() + "': " + ec.message());
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path tmp =
      path.parent_path() /
      ("." + path.filename().string() + ".tmp." + std::to_string(static_cast<long>(::getpid())));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) ThrowSystemError("cannot write '" + tmp.string() + "'", errno);
  const auto fail = [&](const std::string& what) {
    const int error = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    ThrowSystemError(what, error);
  };
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write '" + tmp.string() + "'");
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("cannot flush '" + tmp.string() + "'");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    ThrowSystemError("cannot write '" + tmp.string() + "'", error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    ThrowSystemError("cannot rename '" + tmp.string() + "' to '" + path.string() + "'", error);
  }
}

std::filesystem::path ResolveConfigPath(const std::string& text,
                                        const std::filesystem::path& root) {
  constexpr std::string_view kShared = "../shared/";
  const char* shared = std::getenv("MOTID_SHARED");
  std::filesystem::path path;
  if (shared && *shared && text.rfind(kShared, 0) == 0) {
    path = std::filesystem::path(shared) / text.substr(kShared.size());
  } else {
    path = text;
    if (path.is_relative()) path = root / path;
  }
  return path.lexically_normal();
}

std::string FormatShortest(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

Model LoadModel(const std::string& spec, const std::string& what) {
  if (spec.size() > 5 && spec.compare(spec.size() - 5, 5, ".urdf") == 0) {
    try {
      return ReadUrdf(spec);
    } catch (const Error& e) {
      throw Error(what + ": " + e.what());
    }
  }
  return MakeBuiltinModel(spec, what);
}

}  // namespace motid::app
