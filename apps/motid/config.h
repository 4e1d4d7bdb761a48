// The one config layer of the motid command: a YAML file with command-line overrides as an
// overlay, the project root and $MOTID_SHARED resolved once, typed accessors whose every error
// names the file, line and key path (or the option), and the one way to load a model.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "motid/core/error.h"
#include "motid/core/text_file.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid::app {

/// The accepted built-in model names, for help texts and error messages.
inline constexpr std::string_view kModelSpecHelp = "spherical5, humanoid, serialN or random:N:SEED";

/// The most worker threads any key or option may ask for (0 asks for one per core). Far more
/// than the cores of any machine motid runs on; larger counts exhaust TBB's arenas.
inline constexpr int kMaxThreads = 1024;

// Bounds of the sizes the input controls (docs/robustness.md). Each is far beyond any useful
// request; it keeps a typo (1e12 for 1e2) from allocating gigabytes or running for hours before
// anything is printed. Checked up front, naming the key and the bound (exit 2).
/// Samples of one time grid: rate x duration, or duration / step.
inline constexpr double kMaxGridSamples = 1e6;
/// Random or optimised starts, baseline trajectories.
inline constexpr int kMaxStarts = 10000;
/// B-spline bases or Fourier harmonics of one joint trajectory.
inline constexpr int kMaxBases = 10000;
/// Pictures of one request (snapshots, plotted joints).
inline constexpr int kMaxSnapshots = 1000;
/// Entries of one dense Jacobian written as text (about 25 bytes each).
inline constexpr double kMaxJacobianEntries = 1e7;
/// Links of a built-in model (serialN, random:N:SEED). A model's tables grow with the sum of its
/// links' depths, N^2 / 2 for a chain.
inline constexpr int kMaxBuiltinLinks = 10000;
/// Width or height of a picture or video frame [pixels].
inline constexpr int kMaxImageSide = 8192;

/// Throws motid::Error naming `where` when a grid over `duration` seconds sampled at `rate_hz`
/// has more than kMaxGridSamples samples (also for non-finite products).
void CheckGridSamples(double duration, double rate_hz, const std::string& where);

/// The most values (mapping entries, list items, with aliases expanded) a config may hold.
inline constexpr std::size_t kMaxConfigNodes = 1000000;

/// How a model file is read (LoadModel); the inertia and geometry options are URDF's.
struct ModelLoadOptions {
  bool read_inertials = true;  ///< false: URDF <inertial> elements are ignored (massless links)
  bool zero_inertia_as_point_mass = false;  ///< a URDF inertia of all zeros becomes 1e-9 kg m^2
  /// A URDF link with mass and an all-zero inertia tensor is an error (excitation, whose criteria
  /// need every inertia); otherwise it is read as a point mass with a warning (docs/urdf.md).
  bool reject_zero_inertia = false;
  bool read_geometry = true;  ///< URDF visual geometry (meshes) for pictures
};

/// A built-in model by name: "spherical5", "humanoid", "serialN" (N >= 1, e.g. serial7) or
/// "random:N:SEED" (a random tree of N links from MakeRandomTree).
Model MakeBuiltinModel(std::string_view spec, std::string_view what);

/// Every model the command reads goes through here: a URDF file (a path ending in .urdf), an
/// OpenSim model (.osim, read by motid::LoadModel: coupled joints, OpenSim's coordinate names and
/// units; read_inertials = false makes its bodies massless, the other options are URDF's) or a
/// built-in model (MakeBuiltinModel). Errors are prefixed with `what` (the option or key).
Model LoadModel(const std::string& spec, const std::string& what,
                const ModelLoadOptions& options = {});

/// A file named in a config: relative paths are relative to `root`, except that "../shared/..."
/// is taken from $MOTID_SHARED when that is set. The result is lexically normal.
std::filesystem::path ResolveConfigPath(const std::string& text, const std::filesystem::path& root);

/// An enum value by name, for Config::Enum: {"ols", IdentifyMethod::kOls}, ...
template <typename E>
using EnumTable = std::initializer_list<std::pair<std::string_view, E>>;

/// A YAML config. Lookups throw motid::Error naming the file, line and key path, or the
/// command-line option that overrode the key.
class Config {
 public:
  /// Reads and parses `path`; the top level must be a mapping (an empty file is an empty one).
  /// A folder, malformed YAML and a key repeated in one mapping (both lines named) are errors.
  /// The project root is the config's folder, or `project_root` (relative to it) when given.
  /// An empty `path` is an empty config whose root is the working folder.
  static Config Load(const std::string& path);

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }
  /// The folder relative paths of the config are taken from.
  const std::filesystem::path& project_root() const { return project_root_; }

  /// Sets `key_path` ("solver.threads") to the scalar `value` given as command-line `option`:
  /// the overlay wins over the file, and messages about the key name the option.
  void Override(const std::string& key_path, const std::string& value, const std::string& option);

  /// "file:line: key_path" (or the overriding option) for messages about `node`.
  std::string Where(const YAML::Node& node, std::string_view key_path) const;

  /// Rejects any key of mapping `node` (at `key_path`, "" for the top level) not in `allowed`,
  /// and a `node` that is not a mapping.
  void Keys(const YAML::Node& node, std::string_view key_path,
            std::initializer_list<std::string_view> allowed) const;
  void Keys(const YAML::Node& node, std::string_view key_path,
            const std::vector<std::string_view>& allowed) const;
  /// Throws unless the top level has `key`; `what` says what the key is for.
  YAML::Node Require(std::string_view key, std::string_view what = {}) const;
  bool Has(std::string_view key) const;
  /// The scalar, or the list of numbers, at the top-level `key` (which must exist).
  std::string GetString(std::string_view key) const;
  VectorX GetNumberList(std::string_view key) const;

  // ---- typed values of `node`, found at `key` (the key path named in errors) ----
  std::string String(const YAML::Node& node, const std::string& key) const;
  double Number(const YAML::Node& node, const std::string& key) const;
  /// A number that may also be inf or -inf (".inf" in YAML).
  double NumberOrInfinity(const YAML::Node& node, const std::string& key) const;
  double Positive(const YAML::Node& node, const std::string& key) const;
  double NonNegative(const YAML::Node& node, const std::string& key) const;
  /// An integer in [lo, hi].
  int Integer(const YAML::Node& node, const std::string& key, int lo, int hi = 1000000000) const;
  /// A worker-thread count: an integer in [0, kMaxThreads], 0 for one per core.
  int Threads(const YAML::Node& node, const std::string& key) const;
  /// true/yes/on or false/no/off.
  bool Bool(const YAML::Node& node, const std::string& key) const;
  /// A list of numbers; with `size` >= 0 exactly that many, and a single number is broadcast
  /// when `broadcast`. With `infinite` the items may be inf or -inf.
  VectorX Numbers(const YAML::Node& node, const std::string& key, int size = -1,
                  bool broadcast = true, bool infinite = false) const;
  /// A list of names; a single name is a list of one when `single`.
  std::vector<std::string> Strings(const YAML::Node& node, const std::string& key,
                                   bool single = false) const;
  /// A path relative to the project root (ResolveConfigPath) that must be an existing regular
  /// file (not a folder, device or pipe).
  std::filesystem::path Path(const YAML::Node& node, const std::string& key) const;
  /// A path relative to the project root that need not exist.
  std::filesystem::path OutputPath(const YAML::Node& node, const std::string& key) const;
  /// The model named at `key` (LoadModel; file names relative to the project root).
  Model LoadModelAt(const YAML::Node& node, const std::string& key,
                    const ModelLoadOptions& options = {}) const;

  /// One of the names of `table`: "'x' is not one of a, b, c" otherwise.
  template <typename E>
  E Enum(const YAML::Node& node, const std::string& key, EnumTable<E> table) const {
    const std::string text = String(node, key);
    for (const auto& [name, value] : table)
      if (name == text) return value;
    throw EnumError(Where(node, key), text, Names(table));
  }

  /// The same for a value from the command line, `option` naming it in errors.
  template <typename E>
  static E EnumFromText(const std::string& text, const std::string& option, EnumTable<E> table) {
    for (const auto& [name, value] : table)
      if (name == text) return value;
    throw EnumError(option, text, Names(table));
  }

  /// The error of an unknown enum name (the only place that text is made).
  static Error EnumError(const std::string& where, const std::string& text,
                         const std::string& names);

 private:
  Config(std::string path, YAML::Node root, std::filesystem::path project_root)
      : path_(std::move(path)), root_(std::move(root)), project_root_(std::move(project_root)) {}

  template <typename E>
  static std::string Names(EnumTable<E> table) {
    std::string names;
    for (const auto& entry : table) names += (names.empty() ? "" : ", ") + std::string(entry.first);
    return names;
  }

  std::string path_;
  YAML::Node root_;
  std::filesystem::path project_root_;
  std::map<std::string, std::string, std::less<>> overrides_;  ///< key path -> option
};

}  // namespace motid::app
