// The shared datasets (../shared next to the project, or MOTID_SHARED) for tests that skip
// with a message when they are absent: the one lookup of every test program.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace motid::testing {

/// The shared data folder: $MOTID_SHARED, else $MOTID_SOURCE_DIR/../shared (ctest sets
/// MOTID_SOURCE_DIR); nullopt if it does not exist.
std::optional<std::filesystem::path> SharedDir();

/// SharedDir() / relative if that file or folder exists, else nullopt.
std::optional<std::filesystem::path> SharedPath(const std::string& relative);

/// SharedDir() / relative if that is a regular file, else nullopt.
std::optional<std::filesystem::path> SharedFile(const std::string& relative);

}  // namespace motid::testing

/// Skips the test when the shared file is absent; otherwise binds `var` to its path.
#define MOTID_SHARED_FILE_OR_SKIP(var, relative)                                                 \
  const std::optional<std::filesystem::path> var##_opt = ::motid::testing::SharedFile(relative); \
  if (!var##_opt)                                                                                \
    GTEST_SKIP() << "shared data file '" << (relative)                                           \
                 << "' not found (set MOTID_SHARED or place shared/ next to the project)";       \
  const std::filesystem::path var = *var##_opt
