// The contract every motid subcommand follows (docs/apps.md):
//   motid SUB [CONFIG.yaml] [--out DIR] [options]
// exit 0 on success, 1 when the computation (or writing its results) fails, 2 on bad input with
// one error line on stderr naming the option, field or file; progress goes to stderr, results to
// stdout and, with --out, atomically written files in DIR.
#pragma once

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "motid/core/error.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace CLI {
class App;
}  // namespace CLI

namespace motid::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;   ///< the computation or writing its results failed
inline constexpr int kExitBadInput = 2;  ///< bad options, numbers, sizes, models or files

// Bad input is reported by throwing motid::Error (the library's exception for invalid user input)
// with a message that starts with the option, field or file at fault; any other exception counts
// as a failed computation.

/// What a subcommand runs once the command line has been parsed; returns the exit code.
using SubcommandAction = std::function<int()>;

/// One entry of the subcommand registry (main.cc): `add` declares the subcommand's options on
/// `command` (created by main with `name` and `summary`) and returns the action to run.
struct Subcommand {
  std::string_view name;
  std::string_view summary;
  SubcommandAction (*add)(CLI::App* command);
};

/// Options shared by all subcommands: the optional positional CONFIG.yaml and --out DIR.
struct CommonOptions {
  std::string config_path;  ///< empty: no config file
  std::string out_dir;      ///< empty: write no files
};

/// Declares CONFIG and --out on `command`, bound to `options` (which must outlive parsing).
void AddCommonOptions(CLI::App* command, CommonOptions* options);

/// Progress line "motid SUB: message" on stderr.
void Progress(std::string_view subcommand, std::string_view message);

// ---- values from the command line or a config file ----

/// Parses a decimal floating-point number (finite; optional leading '+').
/// @param what  the option or field named in the error, e.g. "--q" or "config.yaml:3: q".
double ParseNumber(std::string_view text, std::string_view what);

/// Parses a comma-separated list of numbers ("0.1,-2,3e-2"; blanks around items are allowed; an
/// empty text is an empty vector).
VectorX ParseNumberList(std::string_view text, std::string_view what);

/// Throws unless `values` has `expected` entries; the message states the expected size.
void CheckSize(const VectorX& values, int expected, std::string_view what, std::string_view reason);

/// A built-in model by name: "spherical5", "humanoid", "serialN" (N >= 1, e.g. serial7) or
/// "random:N:SEED" (a random tree of N links from MakeRandomTree).
Model MakeBuiltinModel(std::string_view spec, std::string_view what);

/// A model from a URDF file (a path ending in .urdf) or a built-in model (MakeBuiltinModel).
Model LoadModel(const std::string& spec, const std::string& what);

/// The accepted model names, for help texts and error messages.
inline constexpr std::string_view kModelSpecHelp = "spherical5, humanoid, serialN or random:N:SEED";

// ---- config files ----

/// A YAML config file. Lookups throw motid::Error naming the file, line and key path.
class ConfigFile {
 public:
  /// Reads and parses `path`; the top level must be a mapping (an empty file is an empty one).
  static ConfigFile Load(const std::string& path);

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }

  /// Rejects any key of mapping `node` (at `key_path`, "" for the top level) not in `allowed`.
  void CheckKeys(const YAML::Node& node, std::string_view key_path,
                 std::initializer_list<std::string_view> allowed) const;

  /// "file:line: key_path" for messages about `node`.
  std::string Where(const YAML::Node& node, std::string_view key_path) const;

  /// The scalar at `key` of the top level as a string.
  std::string GetString(std::string_view key) const;
  /// The sequence of numbers at `key` of the top level.
  VectorX GetNumberList(std::string_view key) const;
  bool Has(std::string_view key) const;

 private:
  ConfigFile(std::string path, YAML::Node root) : path_(std::move(path)), root_(std::move(root)) {}
  YAML::Node Get(std::string_view key) const;

  std::string path_;
  YAML::Node root_;
};

// ---- results ----

/// Creates `dir` (and its parents) if needed. Throws motid::Error if it exists as a non-directory.
void PrepareOutputDirectory(const std::filesystem::path& dir, std::string_view what);

/// Writes `contents` to `path` atomically: a temporary file in the same folder, flushed to disk,
/// then renamed over `path`. Throws std::runtime_error on failure and leaves no temporary behind.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// A file named in a config: relative paths are relative to `root` (the project root the config
/// names), except that "../shared/..." is taken from $MOTID_SHARED when that is set, so that the
/// shared datasets can live elsewhere. The result is lexically normal; it need not exist.
std::filesystem::path ResolveConfigPath(const std::string& text, const std::filesystem::path& root);

/// Shortest decimal text that reads back as exactly `x` ("nan", "inf" for non-finite values).
std::string FormatShortest(double x);

}  // namespace motid::app
