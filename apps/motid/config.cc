#include "config.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>

#include "common.h"
#include "motid/model/builders.h"
#include "motid/model/model_file.h"
#include "motid/model/urdf.h"

namespace motid::app {

namespace fs = std::filesystem;

namespace {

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

// The URDF reader needs a positive definite inertia tensor; a point mass (all three diagonal
// entries zero) gets 1e-9 kg m^2 on the diagonal, far below any torque it could cause.
std::string PointMassInertias(std::string xml) {
  static const std::regex tag(R"(<inertia\s[^>]*>)");
  static const std::regex diag(R"###((i(xx|yy|zz))\s*=\s*"([^"]*)")###");
  std::string out;
  auto begin = std::sregex_iterator(xml.begin(), xml.end(), tag);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    std::string t = it->str();
    bool all_zero = true;
    int found = 0;
    for (auto d = std::sregex_iterator(t.begin(), t.end(), diag); d != std::sregex_iterator();
         ++d, ++found)
      all_zero = all_zero && std::strtod((*d)[3].str().c_str(), nullptr) == 0.0;
    if (found == 3 && all_zero) t = std::regex_replace(t, diag, "$1=\"1e-9\"");
    out += xml.substr(last, static_cast<std::size_t>(it->position()) - last) + t;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + xml.substr(last);
}

// Without <inertial> elements every link reads as massless (enough for kinematics).
std::string WithoutInertials(std::string xml) {
  for (std::size_t a; (a = xml.find("<inertial")) != std::string::npos;) {
    const std::size_t b = xml.find("</inertial>", a);
    if (b == std::string::npos) break;
    xml.erase(a, b + 11 - a);
  }
  return xml;
}

// yaml-cpp keeps every entry of a mapping, and lookups find the first: a repeated key would be
// ignored silently, so it is rejected with the lines of both. Aliases share nodes, so a walk can
// grow exponentially ("billion laughs"); the walk stops at kMaxConfigNodes.
void RejectDuplicateKeys(const YAML::Node& node, const std::string& path, std::size_t* visited) {
  if (++*visited > kMaxConfigNodes)
    throw Error(path + ": the config expands to more than " + std::to_string(kMaxConfigNodes) +
                " values (aliases?)");
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) RejectDuplicateKeys(item, path, visited);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int, std::less<>> lines;  // key -> line of its first occurrence
  for (const auto& entry : node) {
    if (entry.first.IsScalar()) {
      const auto [it, fresh] = lines.emplace(entry.first.Scalar(), entry.first.Mark().line + 1);
      if (!fresh)
        throw Error(path + ":" + std::to_string(entry.first.Mark().line + 1) + ": duplicate key '" +
                    entry.first.Scalar() + "' (first at " + path + ":" +
                    std::to_string(it->second) + ")");
    }
    RejectDuplicateKeys(entry.second, path, visited);
  }
}

// A folder or a binary file read as XML gives the parser's "document empty" at 0:0; name them.
void CheckTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(what + ": " + path + " is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  char head[4096];
  in.read(head, sizeof head);
  if (std::memchr(head, '\0', static_cast<std::size_t>(in.gcount())) != nullptr)
    throw Error(what + ": " + path + " is a binary file, not a URDF (XML text)");
}

// A model file by its extension, case-insensitively (as motid::LoadModel reads it).
bool HasExtension(std::string_view spec, std::string_view ext) {
  if (spec.size() <= ext.size()) return false;
  const std::string_view tail = spec.substr(spec.size() - ext.size());
  for (std::size_t i = 0; i < ext.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(tail[i])) != ext[i]) return false;
  return true;
}

bool IsUrdf(std::string_view spec) { return HasExtension(spec, ".urdf"); }
bool IsOsim(std::string_view spec) { return HasExtension(spec, ".osim"); }

// The same tree with every body massless.
Model WithoutMasses(const Model& model) {
  ModelBuilder builder(model.name());
  builder.SetGravity(model.gravity());
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& l = model.link(i);
    builder.AddLink(l.name, l.parent, l.joint, l.placement, SpatialInertia(), l.joint_name);
    builder.SetLimits(i, l.limits);
    builder.SetCoordinateNames(i, l.coordinate_names);
  }
  return builder.Finalize();
}

// An OpenSim model: its coordinates keep OpenSim's names (Link::coordinate_names) and units.
// URDF options that make no sense for it are applied to the bodies it has: without inertials
// every body is massless. The elements the reader skipped are listed once on stderr.
Model LoadOsimModel(const std::string& spec, const ModelLoadOptions& options) {
  LoadedModel loaded = motid::LoadModel(spec);
  for (const std::string& line : loaded.ignored) std::cerr << "motid: " << line << "\n";
  if (options.read_inertials) return std::move(loaded.model);
  return WithoutMasses(loaded.model);
}

}  // namespace

// ---- models ----

Model MakeBuiltinModel(std::string_view spec, std::string_view what) {
  // Bounds keep a typo from allocating gigabytes; they are far beyond any useful built-in model.
  constexpr int kMaxLinks = kMaxBuiltinLinks;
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
  // A file name that is not a URDF (model.xml, arm.sdf) is not a misspelt built-in name.
  if (fs::path(spec).has_extension() || spec.find('/') != std::string_view::npos)
    throw bad("'" + std::string(spec) +
              "' is neither a built-in model nor a URDF file (a path ending in .urdf)");
  throw bad("unknown model '" + std::string(spec) + "'");
}

Model LoadModel(const std::string& spec, const std::string& what, const ModelLoadOptions& options) {
  if (IsOsim(spec)) {
    try {
      return LoadOsimModel(spec, options);
    } catch (const Error& e) {
      throw Error(what + ": " + e.what());
    }
  }
  if (!IsUrdf(spec)) return MakeBuiltinModel(spec, what);
  CheckTextFile(spec, what);
  try {
    UrdfOptions urdf;
    urdf.read_geometry = options.read_geometry;
    // The subcommands draw links as sticks and compute nothing from meshes: a mesh that cannot be
    // found (an unresolved package://) is skipped with a warning on stderr, not an error.
    urdf.missing_meshes = UrdfMissingMesh::kSkipWithWarning;
    urdf.zero_inertia =
        options.reject_zero_inertia ? UrdfZeroInertia::kReject : UrdfZeroInertia::kAcceptZero;
    UrdfModel read;
    if (options.read_inertials && !options.zero_inertia_as_point_mass) {
      read = ReadUrdfModel(spec, urdf);
    } else {
      std::string xml = ReadTextFile(spec, "the URDF");
      if (!options.read_inertials) xml = WithoutInertials(std::move(xml));
      if (options.zero_inertia_as_point_mass) xml = PointMassInertias(std::move(xml));
      read = ParseUrdfModel(xml, spec, urdf);
    }
    for (const std::string& warning : read.warnings)
      std::cerr << "motid: warning: " << warning << "\n";
    return std::move(read.model);
  } catch (const Error& e) {
    throw Error(what + ": " + e.what());
  }
}

fs::path ResolveConfigPath(const std::string& text, const fs::path& root) {
  constexpr std::string_view kShared = "../shared/";
  const char* shared = std::getenv("MOTID_SHARED");
  fs::path path;
  if (shared && *shared && text.rfind(kShared, 0) == 0) {
    path = fs::path(shared) / text.substr(kShared.size());
  } else {
    path = text;
    if (path.is_relative()) path = root / path;
  }
  return path.lexically_normal();
}

void CheckGridSamples(double duration, double rate_hz, const std::string& where) {
  const double samples = duration * rate_hz + 1.0;
  if (samples <= kMaxGridSamples) return;
  throw Error(where + ": " + FormatShortest(duration) + " s at " + FormatShortest(rate_hz) +
              " Hz is " + FormatShortest(duration * rate_hz) + " samples, more than the bound of " +
              FormatShortest(kMaxGridSamples) + " samples per time grid");
}

// ---- the config ----

Config Config::Load(const std::string& path) {
  if (path.empty()) return Config("", YAML::Node(YAML::NodeType::Map), fs::current_path());
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not a config file");
  // A device or pipe (/dev/zero) would be read forever.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw Error(path + ": is not a regular file");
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
  std::size_t visited = 0;
  RejectDuplicateKeys(root, path, &visited);
  if (!root.IsMap())
    throw Error(path + ":" + std::to_string(root.Mark().line + 1) +
                ": the top level must be a mapping of keys to values");
  Config config(path, root, fs::absolute(path).parent_path());
  if (const YAML::Node pr = root["project_root"]) {
    if (!pr.IsScalar())
      throw Error(config.Where(pr, "project_root") + ": expected a folder, relative to the config");
    config.project_root_ = (config.project_root_ / pr.Scalar()).lexically_normal();
  }
  return config;
}

void Config::Override(const std::string& key_path, const std::string& value,
                      const std::string& option) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key_path.find('.', start);
    parts.push_back(key_path.substr(start, dot == std::string::npos ? dot : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // yaml-cpp nodes are handles: walk down, creating mappings, and set the leaf.
  YAML::Node node = root_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = node[parts[i]];
    if (!child || !child.IsMap()) {
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[parts[i]];
    }
    node.reset(child);
  }
  node[parts.back()] = value;
  overrides_[key_path] = option;
}

std::string Config::Where(const YAML::Node& node, std::string_view key_path) const {
  if (const auto it = overrides_.find(key_path); it != overrides_.end()) return it->second;
  std::string where = path_;
  if (node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  if (!key_path.empty()) where += (where.empty() ? "" : ": ") + std::string(key_path);
  return where;
}

void Config::Keys(const YAML::Node& node, std::string_view key_path,
                  std::initializer_list<std::string_view> allowed) const {
  Keys(node, key_path, std::vector<std::string_view>(allowed));
}

void Config::Keys(const YAML::Node& node, std::string_view key_path,
                  const std::vector<std::string_view>& allowed) const {
  if (!node.IsMap()) throw Error(Where(node, key_path) + ": expected a mapping of keys");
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

YAML::Node Config::Require(std::string_view key, std::string_view what) const {
  const YAML::Node node = root_[std::string(key)];
  if (!node)
    throw Error((path_.empty() ? std::string("CONFIG") : path_) + ": missing key '" +
                std::string(key) + "'" + (what.empty() ? "" : " (" + std::string(what) + ")"));
  return node;
}

bool Config::Has(std::string_view key) const { return static_cast<bool>(root_[std::string(key)]); }

std::string Config::GetString(std::string_view key) const {
  return String(Require(key), std::string(key));
}

VectorX Config::GetNumberList(std::string_view key) const {
  return Numbers(Require(key), std::string(key), -1, false);
}

std::string Config::String(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) throw Error(Where(node, key) + ": expected a single value");
  return node.Scalar();
}

double Config::Number(const YAML::Node& node, const std::string& key) const {
  return ParseNumber(String(node, key), Where(node, key));
}

double Config::NumberOrInfinity(const YAML::Node& node, const std::string& key) const {
  const std::string s = String(node, key);
  if (s == "inf" || s == ".inf" || s == "+inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf" || s == "-.inf") return -std::numeric_limits<double>::infinity();
  return ParseNumber(s, Where(node, key));
}

double Config::Positive(const YAML::Node& node, const std::string& key) const {
  const double x = Number(node, key);
  if (!(x > 0.0)) throw Error(Where(node, key) + ": must be > 0, got " + FormatShortest(x));
  return x;
}

double Config::NonNegative(const YAML::Node& node, const std::string& key) const {
  const double x = Number(node, key);
  if (!(x >= 0.0)) throw Error(Where(node, key) + ": must be >= 0, got " + FormatShortest(x));
  return x;
}

int Config::Integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
  const double x = Number(node, key);
  if (x != std::floor(x) || x < lo || x > hi) {
    const std::string range = hi >= 1000000000
                                  ? ">= " + std::to_string(lo)
                                  : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    throw Error(Where(node, key) + ": expected an integer " + range + ", got " + String(node, key));
  }
  return static_cast<int>(x);
}

int Config::Threads(const YAML::Node& node, const std::string& key) const {
  return Integer(node, key, 0, kMaxThreads);
}

bool Config::Bool(const YAML::Node& node, const std::string& key) const {
  const std::string s = String(node, key);
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  throw Error(Where(node, key) + ": expected true or false, got '" + s + "'");
}

VectorX Config::Numbers(const YAML::Node& node, const std::string& key, int size, bool broadcast,
                        bool infinite) const {
  const auto one = [&](const YAML::Node& n, const std::string& k) {
    return infinite ? NumberOrInfinity(n, k) : Number(n, k);
  };
  if (node.IsScalar() && size >= 1 && broadcast) return VectorX::Constant(size, one(node, key));
  if (!node.IsSequence())
    throw Error(Where(node, key) + ": expected a list of numbers, e.g. [0.1, 0.2]");
  if (size >= 0 && static_cast<int>(node.size()) != size)
    throw Error(Where(node, key) + ": expected " + std::to_string(size) + " numbers, got " +
                std::to_string(node.size()));
  VectorX values(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i)
    values[static_cast<Eigen::Index>(i)] = one(node[i], key + "[" + std::to_string(i) + "]");
  return values;
}

std::vector<std::string> Config::Strings(const YAML::Node& node, const std::string& key,
                                         bool single) const {
  if (single && node.IsScalar()) return {node.Scalar()};
  if (!node.IsSequence()) throw Error(Where(node, key) + ": expected a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(String(node[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

fs::path Config::Path(const YAML::Node& node, const std::string& key) const {
  const fs::path path = OutputPath(node, key);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(Where(node, key) + ": no such file " + path.string());
  // A device or pipe (/dev/zero) would be read forever; a folder is not a file.
  if (!fs::is_regular_file(path, ec))
    throw Error(Where(node, key) + ": " + path.string() + " is not a regular file");
  return path;
}

fs::path Config::OutputPath(const YAML::Node& node, const std::string& key) const {
  return ResolveConfigPath(String(node, key), project_root_);
}

Model Config::LoadModelAt(const YAML::Node& node, const std::string& key,
                          const ModelLoadOptions& options) const {
  const std::string spec = String(node, key);
  if (!IsUrdf(spec) && !IsOsim(spec)) return MakeBuiltinModel(spec, Where(node, key));
  return LoadModel(Path(node, key).string(), Where(node, key), options);
}

Error Config::EnumError(const std::string& where, const std::string& text,
                        const std::string& names) {
  return Error(where + ": '" + text + "' is not one of " + names);
}

}  // namespace motid::app
