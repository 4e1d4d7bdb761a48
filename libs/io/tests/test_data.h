// Locating the shared reference data and making scratch folders for the io tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "motid/core/error.h"

namespace motid::testing {

/// The shared data folder: $MOTID_SHARED, else $MOTID_SOURCE_DIR/../shared; nullopt if it does
/// not exist.
std::optional<std::filesystem::path> SharedDir();

/// SharedDir() / relative if that file exists, else nullopt.
std::optional<std::filesystem::path> SharedFile(const std::string& relative);

/// A fresh empty folder, removed with its contents when the object goes.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Writes `contents` to `path` (test input; not atomic).
void WriteText(const std::filesystem::path& path, const std::string& contents);

/// Success if `f()` throws motid::Error whose message holds every one of `parts`; failure if it
/// returns, throws anything else or the message lacks a part.
template <typename F>
::testing::AssertionResult ThrowsErrorWith(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const std::string& p : parts)
      if (what.find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "message '" << what << "' lacks '" << p << "'";
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-motid exception: " << e.what();
  } catch (...) {
    return ::testing::AssertionFailure() << "threw a non-std exception";
  }
  return ::testing::AssertionFailure() << "no exception";
}

/// Success if `f()` returns or throws motid::Error; failure on any other exception.
template <typename F>
::testing::AssertionResult ReturnsOrThrowsError(F&& f) {
  try {
    f();
  } catch (const Error&) {
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-motid exception: " << e.what();
  } catch (...) {
    return ::testing::AssertionFailure() << "threw a non-std exception";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace motid::testing

/// Skips the test when the shared file is absent; otherwise binds `var` to its path.
#define MOTID_SHARED_FILE_OR_SKIP(var, relative)                                                 \
  const std::optional<std::filesystem::path> var##_opt = ::motid::testing::SharedFile(relative); \
  if (!var##_opt)                                                                                \
    GTEST_SKIP() << "shared data file '" << (relative)                                           \
                 << "' not found (set MOTID_SHARED or place shared/ next to the project)";       \
  const std::filesystem::path var = *var##_opt
