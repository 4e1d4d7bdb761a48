// The contract every motid subcommand follows (docs/apps.md):
//   motid SUB [CONFIG.yaml] [--out DIR] [options]
// exit 0 on success, 1 when the computation (or writing its results) fails, 2 on bad input with
// one error line on stderr naming the option, field or file; progress goes to stderr, results to
// stdout and, with --out, atomically written files in DIR.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "config.h"
#include "motid/core/atomic_file.h"
#include "motid/core/error.h"
#include "motid/core/format.h"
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

/// Parses a decimal floating-point number (finite; optional leading '+').
/// @param what  the option or field named in the error, e.g. "--q" or "config.yaml:3: q".
double ParseNumber(std::string_view text, std::string_view what);

/// Parses a comma-separated list of numbers ("0.1,-2,3e-2"; blanks around items are allowed; an
/// empty text is an empty vector).
VectorX ParseNumberList(std::string_view text, std::string_view what);

/// Throws unless `values` has `expected` entries; the message states the expected size.
void CheckSize(const VectorX& values, int expected, std::string_view what, std::string_view reason);

// ---- results ----

/// Creates `dir` (and its parents) if needed; every subcommand calls it before any work for its
/// output folder. An output folder that exists as a file, cannot be created or is not writable
/// is bad input: motid::Error (exit 2) naming `what`.
void PrepareOutputDirectory(const std::filesystem::path& dir, std::string_view what);

}  // namespace motid::app
