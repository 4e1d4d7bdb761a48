// The contract every motid subcommand follows (docs/apps.md):
//   motid SUB [CONFIG.yaml] [--out DIR] [options]
// exit 0 on success, 1 when the computation (or writing its results) fails, 2 on bad input with
// one error line on stderr naming the option, field or file; progress goes to stderr, results to
// stdout and, with --out, atomically written files in DIR.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config.h"
#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/core/format.h"
#include "motid/core/json_writer.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace motid::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;   ///< the computation or writing its results failed
inline constexpr int kExitBadInput = 2;  ///< bad options, numbers, sizes, models or files

// Bad input is reported by throwing motid::Error (the library's exception for invalid user input)
// with a message that starts with the option, field or file at fault; a ComputationError (the
// other tier of motid::Error) or any other exception counts as a failed computation.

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

/// Comma-separated numbers (ParseNumbers of core/format.h, as is ParseNumber) as a vector.
inline VectorX ParseNumberList(std::string_view text, std::string_view what) {
  const std::vector<double> v = ParseNumbers(text, what);
  return Eigen::Map<const VectorX>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// Throws unless `values` has `expected` entries; the message states the expected size.
void CheckSize(const VectorX& values, int expected, std::string_view what, std::string_view reason);

// ---- settings that are options and config keys alike ----

/// The command-line options of a subcommand whose every setting is also a config key: each key
/// `foo_bar` is the option --foo-bar, bound to values[key].
struct KeyOptions {
  std::vector<std::string> keys;  ///< in the order they were added (and are listed in errors)
  std::map<std::string, std::string> values;
  std::map<std::string, CLI::Option*> options;

  /// Declares --<key> (with '_' as '-') on `command` for each {key, {type name, help}}.
  void Add(CLI::App* command,
           const std::vector<std::pair<std::string, std::pair<std::string, std::string>>>& keys);
};

/// The keys q, qd and qdd of a state (nv comma-separated numbers each, default zeros), for
/// KeyOptions::Add.
std::vector<std::pair<std::string, std::pair<std::string, std::string>>> StateKeys();

/// "--foo-bar" for the key "foo_bar".
std::string OptionName(std::string_view key);

/// The settings of such a subcommand: each from its option if given, else from its config key.
/// Every error names the option, or the file, line and key.
class Settings {
 public:
  /// Loads `config_path` (none when empty) and rejects keys that are not options.
  Settings(const std::string& config_path, const KeyOptions& options);

  /// The text of `key`, and in `what` the option or config location it came from.
  std::optional<std::string> Text(const std::string& key, std::string* what) const;
  std::optional<double> Number(const std::string& key, std::string* what) const;
  /// A list: comma-separated on the command line, a YAML sequence in the config.
  std::optional<VectorX> List(const std::string& key, std::string* what) const;
  /// Names: comma-separated on the command line, a YAML sequence (or one string) in the config.
  std::optional<std::vector<std::string>> Names(const std::string& key, std::string* what) const;
  /// A state vector of `size` values (zeros when not given), `reason` naming the size.
  VectorX State(const std::string& key, int size, const std::string& reason) const;

 private:
  const KeyOptions& options_;
  std::optional<Config> config_;
};

// ---- results ----

/// The first members of every JSON summary: "command" (the subcommand) and "version".
void WriteCommandMembers(std::string_view subcommand, JsonWriter* json);

/// Creates `dir` (and its parents) if needed; every subcommand calls it before any work for its
/// output folder. An output folder that exists as a file, cannot be created or is not writable
/// is bad input: motid::Error (exit 2) naming `what`.
void PrepareOutputDirectory(const std::filesystem::path& dir, std::string_view what);

}  // namespace motid::app
