// The shared runner of the app tests (tests/apps/*_test.cc): runs the built `motid` binary
// (MOTID_APP_PATH) in a fresh folder and checks the app contract of docs/apps.md: exit codes,
// error lines, the table and JSON reports and the files written with --out.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "motid/spatial/types.h"

namespace motid::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

std::string ReadFile(const std::filesystem::path& path);
int CountLines(const std::string& text);
int CountLinesStartingWith(const std::string& text, const std::string& prefix);

/// A YAML sequence of numbers as a vector.
VectorX ToVector(const YAML::Node& node);
/// "v0,v1,..." with 17 significant digits, as the command line takes vectors.
std::string Join(const VectorX& v);
/// A non-zero state of `nv` coordinates, reproducible.
VectorX SampleState(int nv, double scale, double phase);

/// The shared data file `relative` (under $MOTID_SHARED, else $MOTID_SOURCE_DIR/../shared), or
/// nullopt when it is absent.
std::optional<std::filesystem::path> SharedDataFile(const std::string& relative);

/// The project's source folder ($MOTID_SOURCE_DIR, else ".").
std::string SourceDir();

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  /// Runs motid with `args` (no shell), stdout and stderr captured through files.
  RunResult Run(const std::vector<std::string>& args);

  std::filesystem::path WriteConfig(const std::string& name, const std::string& text);

  /// Expects exit 2 with exactly one error line on stderr that contains each of `words`.
  void ExpectBadInput(const RunResult& r, std::initializer_list<std::string> words);

  std::filesystem::path dir_;
};

}  // namespace motid::testing

/// Skips the test unless the shared data file `relative` exists; binds its path to `var`.
#define MOTID_SHARED_DATA_OR_SKIP(var, relative)                                       \
  const auto var##_found = ::motid::testing::SharedDataFile(relative);                 \
  if (!var##_found) GTEST_SKIP() << "shared data file " << (relative) << " not found"; \
  const std::filesystem::path var = *var##_found
