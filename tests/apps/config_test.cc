// The config layer of the motid command (apps/motid/config.h): every key, value and enum error
// of every subcommand is made here, so their texts are pinned here, whole.
#include "config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace motid::app {
namespace {

namespace fs = std::filesystem;

class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "motid_config_test_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Config Write(const std::string& text) {
    path_ = (dir_ / "c.yaml").string();
    std::ofstream(path_) << text;
    return Config::Load(path_);
  }

  /// The message of the motid::Error that `f` throws ("" if none).
  template <typename F>
  static std::string ErrorOf(F&& f) {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.tier(), ErrorTier::kBadInput) << e.what();
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string path_;
};

enum class Colour { kRed, kGreen };
const EnumTable<Colour> kColours = {{"red", Colour::kRed}, {"green", Colour::kGreen}};

TEST_F(ConfigTest, EnumErrorsListTheNames) {
  const Config c = Write("a: 1\ncolour: blue\nshade: green\n");
  EXPECT_EQ(c.Enum(c.root()["shade"], "shade", kColours), Colour::kGreen);
  EXPECT_EQ(ErrorOf([&] { c.Enum(c.root()["colour"], "colour", kColours); }),
            path_ + ":2: colour: 'blue' is not one of red, green");
  EXPECT_EQ(ErrorOf([&] { Config::EnumFromText<Colour>("pink", "--colour", kColours); }),
            "--colour: 'pink' is not one of red, green");
}

TEST_F(ConfigTest, KeyErrorsNameTheFileLineAndKeyPath) {
  const Config c = Write("a: 1\nsolver:\n  treads: 2\n");
  EXPECT_EQ(ErrorOf([&] { c.Keys(c.root(), "", {"a", "solver"}); }), "");
  EXPECT_EQ(ErrorOf([&] {
              c.Keys(c.root()["solver"], "solver", {"threads", "seed"});
            }),
            path_ + ":3: unknown key 'solver.treads' (allowed: threads, seed)");
  EXPECT_EQ(ErrorOf([&] { c.Keys(c.root()["a"], "a", {"x"}); }),
            path_ + ":1: a: expected a mapping of keys");
  EXPECT_EQ(ErrorOf([&] { c.Require("model", "a URDF file"); }),
            path_ + ": missing key 'model' (a URDF file)");
}

TEST_F(ConfigTest, ValueErrors) {
  const Config c = Write(
      "n: -2\nf: 2.5\nb: maybe\nl: [1, x]\nm: [1, 2]\nlist: {a: 1}\nfile: none.csv\nok: off\n"
      "big: .inf\n");
  const YAML::Node r = c.root();
  EXPECT_EQ(ErrorOf([&] { c.Positive(r["n"], "n"); }), path_ + ":1: n: must be > 0, got -2");
  EXPECT_EQ(ErrorOf([&] { c.NonNegative(r["n"], "n"); }), path_ + ":1: n: must be >= 0, got -2");
  EXPECT_EQ(ErrorOf([&] { c.Integer(r["f"], "f", 0); }),
            path_ + ":2: f: expected an integer >= 0, got 2.5");
  EXPECT_EQ(ErrorOf([&] { c.Integer(r["n"], "n", 1, 9); }),
            path_ + ":1: n: expected an integer in [1, 9], got -2");
  EXPECT_EQ(ErrorOf([&] { c.Bool(r["b"], "b"); }),
            path_ + ":3: b: expected true or false, got 'maybe'");
  EXPECT_FALSE(c.Bool(r["ok"], "ok"));  // one boolean vocabulary: true/yes/on, false/no/off
  EXPECT_EQ(ErrorOf([&] { c.Numbers(r["l"], "l"); }), path_ + ":4: l[1]: 'x' is not a number");
  EXPECT_EQ(ErrorOf([&] { c.Numbers(r["m"], "m", 3); }),
            path_ + ":5: m: expected 3 numbers, got 2");
  EXPECT_EQ(ErrorOf([&] { c.Numbers(r["list"], "list"); }),
            path_ + ":6: list: expected a list of numbers, e.g. [0.1, 0.2]");
  EXPECT_EQ(ErrorOf([&] { c.String(r["list"], "list"); }),
            path_ + ":6: list: expected a single value");
  EXPECT_EQ(ErrorOf([&] { c.Number(r["big"], "big"); }), path_ + ":9: big: '.inf' is not a number");
  EXPECT_EQ(c.NumberOrInfinity(r["big"], "big"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(ErrorOf([&] { c.Path(r["file"], "file"); }),
            path_ + ":7: file: no such file " + (dir_ / "none.csv").string());
  EXPECT_EQ(c.Numbers(r["f"], "f", 3), VectorX::Constant(3, 2.5));  // a number is broadcast
}

TEST_F(ConfigTest, FileErrors) {
  EXPECT_EQ(ErrorOf([&] { Write("a: [1, 2\n"); }).rfind(path_ + ":", 0), 0u);
  EXPECT_NE(ErrorOf([&] { Write("a: [1, 2\n"); }).find("malformed YAML"), std::string::npos);
  EXPECT_EQ(ErrorOf([&] { Write("- a\n"); }),
            path_ + ":1: the top level must be a mapping of keys to values");
  EXPECT_EQ(ErrorOf([&] { Write("project_root: [a]\n"); }),
            path_ + ":1: project_root: expected a folder, relative to the config");
  EXPECT_NE(ErrorOf([&] {
              Config::Load((dir_ / "none.yaml").string());
            }).find("none.yaml: cannot read config file"),
            std::string::npos);
}

TEST_F(ConfigTest, OverridesWinAndNameTheOption) {
  Config c = Write("solver: {threads: 2, seed: 1}\n");
  c.Override("solver.threads", "x", "--threads");
  c.Override("output.rate", "50", "--rate");
  EXPECT_EQ(c.Integer(c.root()["solver"]["seed"], "solver.seed", 0), 1);
  EXPECT_EQ(ErrorOf([&] { c.Integer(c.root()["solver"]["threads"], "solver.threads", 0); }),
            "--threads: 'x' is not a number");
  EXPECT_EQ(c.Number(c.root()["output"]["rate"], "output.rate"), 50.0);
}

TEST_F(ConfigTest, PathsAreRelativeToTheProjectRootAndSharedDataToMotidShared) {
  fs::create_directories(dir_ / "project" / "data");
  std::ofstream(dir_ / "project" / "data" / "run.csv") << "t\n";
  const Config c = Write("project_root: project\nrun: data/run.csv\nshared: ../shared/x.c3d\n");
  EXPECT_EQ(c.project_root(), dir_ / "project");
  EXPECT_EQ(c.Path(c.root()["run"], "run"), dir_ / "project" / "data" / "run.csv");
  ::setenv("MOTID_SHARED", "/elsewhere/shared", 1);
  EXPECT_EQ(c.OutputPath(c.root()["shared"], "shared"), fs::path("/elsewhere/shared/x.c3d"));
  ::unsetenv("MOTID_SHARED");
  EXPECT_EQ(c.OutputPath(c.root()["shared"], "shared"), dir_ / "shared" / "x.c3d");
}

TEST_F(ConfigTest, ModelsLoadThroughOneFunction) {
  const Config c = Write("a: serial3\nb: octopus\nc: arm.urdf\n");
  EXPECT_EQ(c.LoadModelAt(c.root()["a"], "a").nv(), 3);
  EXPECT_EQ(
      ErrorOf([&] { c.LoadModelAt(c.root()["b"], "b"); }),
      path_ + ":2: b: unknown model 'octopus' (expected " + std::string(kModelSpecHelp) + ")");
  EXPECT_EQ(ErrorOf([&] { c.LoadModelAt(c.root()["c"], "c"); }),
            path_ + ":3: c: no such file " + (dir_ / "arm.urdf").string());
}

}  // namespace
}  // namespace motid::app
