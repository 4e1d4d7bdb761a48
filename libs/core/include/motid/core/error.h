// The exception type motid throws at I/O and API boundaries, in two tiers.
#pragma once

#include <stdexcept>
#include <string>

namespace motid {

/// What went wrong, and so the exit status of the `motid` command.
enum class ErrorTier {
  kBadInput,           ///< invalid files, configurations, options or model definitions (exit 2)
  kComputationFailed,  ///< valid input, but the computation or writing its results failed (exit 1)
};

/// Thrown on invalid user input (files, configurations, model definitions) and, with the tier
/// kComputationFailed, when a computation on valid input fails. The message names the file, line,
/// element or field at fault.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, ErrorTier tier = ErrorTier::kBadInput)
      : std::runtime_error(what), tier_(tier) {}
  explicit Error(const char* what, ErrorTier tier = ErrorTier::kBadInput)
      : std::runtime_error(what), tier_(tier) {}

  ErrorTier tier() const { return tier_; }

 private:
  ErrorTier tier_;
};

/// An Error of the tier kComputationFailed: the input was valid, the computation (a solver that
/// did not converge, non-finite results, a file that could not be written) was not.
class ComputationError : public Error {
 public:
  explicit ComputationError(const std::string& what) : Error(what, ErrorTier::kComputationFailed) {}
};

/// The exit status of the `motid` command for an error of `tier`: 2 for bad input, 1 otherwise.
constexpr int ExitCodeOf(ErrorTier tier) { return tier == ErrorTier::kBadInput ? 2 : 1; }

}  // namespace motid
