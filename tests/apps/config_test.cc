// The config layer of the motid command (apps/motid/config.h): every key, value and enum error
// of every subcommand is made here, so their texts are pinned here, whole.
#include "config.h"

#include "calibrate_config.h"
#include "excite_config.h"
#include "optimize_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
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

// ---- one validation layer: the file, its keys, the command line and the sizes ----

TEST_F(ConfigTest, RepeatedKeysAreErrorsWithBothLines) {
  path_ = (dir_ / "c.yaml").string();  // Write sets it too, but after the expectations read it
  EXPECT_EQ(ErrorOf([&] { Write("a: 1\nb: 2\na: 3\n"); }),
            path_ + ":3: duplicate key 'a' (first at " + path_ + ":1)");
  EXPECT_EQ(ErrorOf([&] { Write("solver:\n  seed: 1\n  threads: 2\n  seed: 3\n"); }),
            path_ + ":4: duplicate key 'seed' (first at " + path_ + ":2)");
  EXPECT_EQ(ErrorOf([&] { Write("terms:\n  - {a: 1, a: 2}\n"); }),
            path_ + ":2: duplicate key 'a' (first at " + path_ + ":2)");
  EXPECT_EQ(ErrorOf([&] { Write("a: {x: 1}\nb: {x: 1}\n"); }), "");  // same key, other mappings
}

TEST_F(ConfigTest, AFolderIsNotAConfig) {
  EXPECT_EQ(ErrorOf([&] { Config::Load(dir_.string()); }),
            dir_.string() + ": is a folder, not a config file");
}

TEST_F(ConfigTest, AliasBombsStopAtTheNodeBound) {
  // Nine levels of ten aliases each: 10^9 values once expanded.
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string previous = std::string("*a").append(std::to_string(i - 1));
    std::string line = std::string("a").append(std::to_string(i)).append(": &a");
    line.append(std::to_string(i)).append(" [").append(previous);
    for (int k = 1; k < 10; ++k) line.append(", ").append(previous);
    text.append(line).append("]\n");
  }
  EXPECT_NE(ErrorOf([&] { Write(text); }).find("more than 1000000 values"), std::string::npos);
}

TEST_F(ConfigTest, ThreadCountsHaveOneBound) {
  Config c = Write("solver: {threads: 100000}\nik: {threads: 8}\n");
  EXPECT_EQ(ErrorOf([&] { c.Threads(c.root()["solver"]["threads"], "solver.threads"); }),
            path_ + ":1: solver.threads: expected an integer in [0, 1024], got 100000");
  EXPECT_EQ(c.Threads(c.root()["ik"]["threads"], "ik.threads"), 8);
  c.Override("ik.threads", "-2", "--threads");
  EXPECT_EQ(ErrorOf([&] { c.Threads(c.root()["ik"]["threads"], "ik.threads"); }),
            "--threads: expected an integer in [0, 1024], got -2");
}

TEST_F(ConfigTest, GridSizesAreBoundedBeforeSampling) {
  EXPECT_EQ(ErrorOf([] { CheckGridSamples(2.0, 1000.0, "k"); }), "");
  EXPECT_EQ(ErrorOf([] { CheckGridSamples(10.0, 1e12, "c.yaml:3: output.check_rate_hz"); }),
            "c.yaml:3: output.check_rate_hz: 10 s at 1e+12 Hz is 1e+13 samples, more than the "
            "bound of 1e+06 samples per time grid");
  EXPECT_NE(ErrorOf([] { CheckGridSamples(1.0, std::nan(""), "k"); }), "");
}

// The command line goes through the same checks as the config (Config::Override).
constexpr const char* kExcite = R"(model: serial2
trajectory: {kind: fourier, duration: 2, harmonics: 2}
limits: {q_lower: -1, q_upper: 1}
)";

TEST_F(ConfigTest, ExciteOptionsAndSizesAreCheckedLikeKeys) {
  Write(kExcite);
  const auto error = [&](const std::string& extra, auto&& set) {
    std::ofstream(path_) << kExcite << extra;
    ExciteArgs args;
    args.common.config_path = path_;
    set(&args);
    return ErrorOf([&] { ReadExciteRequest(args); });
  };
  const auto none = [](ExciteArgs*) {};
  EXPECT_EQ(error("", none), "");
  EXPECT_EQ(error("", [](ExciteArgs* a) { a->starts = "-3"; }),
            "--starts: expected an integer in [1, 10000], got -3");
  EXPECT_EQ(error("", [](ExciteArgs* a) { a->seed = "-1"; }),
            "--seed: expected an integer >= 0, got -1");
  EXPECT_EQ(error("", [](ExciteArgs* a) { a->threads = "100000"; }),
            "--threads: expected an integer in [0, 1024], got 100000");
  EXPECT_EQ(error("", [](ExciteArgs* a) { a->max_iterations = "-7"; }),
            "--max-iterations: expected an integer >= 0, got -7");
  EXPECT_EQ(error("solver: {starts: 1e9}\n", none),
            path_ + ":4: solver.starts: expected an integer in [1, 10000], got 1e9");
  EXPECT_EQ(error("solver: {baseline: 1e9}\n", none),
            path_ + ":4: solver.baseline: expected an integer in [1, 10000], got 1e9");
  EXPECT_EQ(error("output: {check_rate_hz: 1e12}\n", none),
            path_ +
                ":4: output.check_rate_hz: 2 s at 1e+12 Hz is 2e+12 samples, more than the "
                "bound of 1e+06 samples per time grid");
  std::ofstream(path_) << "model: serial2\ntrajectory: {kind: fourier, duration: 2, harmonics: "
                          "1e9}\n";
  ExciteArgs args;
  args.common.config_path = path_;
  EXPECT_EQ(ErrorOf([&] { ReadExciteRequest(args); }),
            path_ + ":2: trajectory.harmonics: expected an integer in [1, 10000], got 1e9");
}

constexpr const char* kOptimize = R"(model: serial2
trajectory: {num_bases: 14, spacing: 0.1}
terms:
  - {quantity: joint_position, joint: joint1, target: 0.6, time: 0.5}
)";

TEST_F(ConfigTest, OptimizeOptionsGridAndTargetTimesAreChecked) {
  const auto error = [&](const std::string& text, const std::string& iterations = "",
                         const std::string& threads = "") {
    std::ofstream(path_ = (dir_ / "o.yaml").string()) << text;
    OptimizeArgs args;
    args.common.config_path = path_;
    args.max_iterations = iterations;
    args.threads = threads;
    return ErrorOf([&] { ResolveOptimizeRequest(args); });
  };
  EXPECT_EQ(error(kOptimize), "");
  EXPECT_EQ(error(kOptimize, "-7"), "--max-iterations: expected an integer >= 0, got -7");
  EXPECT_EQ(error(kOptimize, "", "-2"), "--threads: expected an integer in [0, 1024], got -2");
  EXPECT_EQ(error(std::string(kOptimize) + "grid: {step: 1e-12}\n"),
            path_ +
                ":5: grid.step: 1 s at 1e+12 Hz is 1e+12 samples, more than the bound of "
                "1e+06 samples per time grid");
  EXPECT_EQ(error(std::string(kOptimize) + "output: {snapshots: 1e9}\n"),
            path_ + ":5: output.snapshots: expected an integer in [2, 1000], got 1e9");
  EXPECT_EQ(error("model: serial2\ntrajectory: {num_bases: 1e9}\nterms: [{quantity: "
                  "joint_position, joint: joint1, target: 0}]\n"),
            path_ + ":2: trajectory.num_bases: expected an integer in [1, 10000], got 1e9");
  // The spline covers [0, (14 - 4) x 0.1] = [0, 1] s.
  EXPECT_EQ(error("model: serial2\ntrajectory: {num_bases: 14, spacing: 0.1}\nterms:\n  - "
                  "{quantity: joint_position, joint: joint1, target: 0.6, time: 1.5}\n"),
            path_ + ":4: terms[0].time: 1.5 s is outside the trajectory's time grid [0, 1] s");
}

TEST_F(ConfigTest, CalibrateRejectsWhatWouldBeSilentlyWrong) {
  fs::create_directories(dir_ / "d");
  std::ofstream(dir_ / "d" / "m.urdf")
      << "<robot name='r'><link name='a'><inertial><mass value='1'/><inertia ixx='1' iyy='1' "
         "izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link></robot>\n";
  std::ofstream(dir_ / "d" / "markers.yaml") << "markers:\n  - {name: M1, link: a, offset: [0, "
                                                "0, 0.1]}\n  - {name: M2, link: a, offset: [0.1, "
                                                "0, 0]}\n";
  std::ofstream(dir_ / "d" / "t.trc") << "x\n";
  const std::string head = "model: d/m.urdf\nmarker_set: d/markers.yaml\nmotion: {file: d/t.trc}\n";
  const auto error = [&](const std::string& extra, const std::string& frames = "") {
    std::ofstream(path_ = (dir_ / "c.yaml").string()) << head << extra;
    CalibrateArgs args;
    args.common.config_path = path_;
    args.max_frames = frames;
    return ErrorOf([&] { ReadCalibrateRequest(args); });
  };
  EXPECT_EQ(error(""), "");
  EXPECT_EQ(error("", "-5"), "--frames: expected an integer >= 0, got -5");
  EXPECT_EQ(error("ik: {threads: 100000}\n"),
            path_ + ":4: ik.threads: expected an integer in [0, 1024], got 100000");
  EXPECT_EQ(error("marker_map: {L1: M1, L2: M1}\n"),
            path_ + ":4: marker_map.L2: marker 'M1' is already the target of label 'L1'");
  EXPECT_EQ(error("geometry: {scale: {lower: -1}}\n"),
            path_ + ":4: geometry.scale.lower: a scale factor must be > 0, got -1");
  EXPECT_EQ(error("video: {fps: 0}\n"), path_ + ":4: video.fps: must be > 0, got 0");
  EXPECT_EQ(error("video: {width: 0}\n"),
            path_ + ":4: video.width: expected an integer in [64, 8192], got 0");
  std::ofstream(path_) << "model: d/m.urdf\nmarker_set: d/markers.yaml\nmotion:\n  file: "
                          "d/t.trc\n  marker_weights: {default: 0}\n";
  CalibrateArgs args;
  args.common.config_path = path_;
  EXPECT_EQ(ErrorOf([&] { ReadCalibrateRequest(args); }),
            path_ + ":5: motion.marker_weights: every marker weight is 0, so no marker is fitted");
}

TEST_F(ConfigTest, ModelNamesThatAreFilesSayWhatIsWrong) {
  fs::create_directories(dir_ / "folder.urdf");
  std::ofstream(dir_ / "bin.urdf", std::ios::binary) << std::string(
      "\x7f"
      "ELF\0\0\0",
      7);
  EXPECT_EQ(ErrorOf([&] { LoadModel((dir_ / "folder.urdf").string(), "--model"); }),
            "--model: " + (dir_ / "folder.urdf").string() + " is a folder, not a file");
  EXPECT_EQ(
      ErrorOf([&] { LoadModel((dir_ / "bin.urdf").string(), "--model"); }),
      "--model: " + (dir_ / "bin.urdf").string() + " is a binary file, not a URDF (XML text)");
  EXPECT_EQ(ErrorOf([&] { LoadModel("model.xml", "--model"); }),
            "--model: 'model.xml' is neither a built-in model nor a URDF file (a path ending in "
            ".urdf) (expected " +
                std::string(kModelSpecHelp) + ")");
  EXPECT_NE(ErrorOf([&] { LoadModel("MODEL.URDF", "--model"); }).find("MODEL.URDF"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { LoadModel("MODEL.URDF", "--model"); }).find("built-in"),
            std::string::npos);  // read as a URDF file (which does not exist)
  EXPECT_EQ(ErrorOf([&] { LoadModel("serial100000", "--model"); }),
            "--model: 'serial100000': N of serialN must be an integer in [1, 10000] (expected " +
                std::string(kModelSpecHelp) + ")");
}

}  // namespace
}  // namespace motid::app
