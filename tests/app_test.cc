// Runs the built `motid` binary (MOTID_APP_PATH) and checks the app contract of docs/apps.md:
// exit codes, error lines, the table and JSON reports and the files written with --out.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/trc.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid {
namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int CountLines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

int CountLinesStartingWith(const std::string& text, const std::string& prefix) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "motid_app_test_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs motid with `args` (no shell), stdout and stderr captured through files.
  RunResult Run(const std::vector<std::string>& args) {
    const fs::path out_path = dir_ / "stdout.txt";
    const fs::path err_path = dir_ / "stderr.txt";
    std::vector<std::string> argv_storage = {MOTID_APP_PATH};
    argv_storage.insert(argv_storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_storage) argv.push_back(a.data());
    argv.push_back(nullptr);

    RunResult result;
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0) ::_exit(127);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    int status = 0;
    if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = ReadFile(out_path);
    result.err = ReadFile(err_path);
    return result;
  }

  fs::path WriteConfig(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  /// Expects exit 2 with exactly one error line on stderr that contains each of `words`.
  void ExpectBadInput(const RunResult& r, std::initializer_list<std::string> words) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
    for (const std::string& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }

  fs::path dir_;
};

VectorX ToVector(const YAML::Node& node) {
  VectorX v(static_cast<Eigen::Index>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = node[i].as<double>();
  return v;
}

std::string Join(const VectorX& v) {
  std::ostringstream s;
  s.precision(17);
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

/// A non-zero state of `nv` coordinates, reproducible.
VectorX SampleState(int nv, double scale, double phase) {
  VectorX v(nv);
  for (int i = 0; i < nv; ++i) v[i] = scale * std::sin(0.7 * i + phase);
  return v;
}

TEST_F(AppTest, HelpListsSubcommandsAndExitsZero) {
  const RunResult r = Run({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("eval"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  const RunResult sub = Run({"eval", "--help"});
  EXPECT_EQ(sub.exit_code, 0) << sub.err;
  EXPECT_NE(sub.out.find("--model"), std::string::npos) << sub.out;
  EXPECT_NE(sub.out.find("--out"), std::string::npos) << sub.out;
}

TEST_F(AppTest, VersionPrintsProjectVersion) {
  const RunResult r = Run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("motid ") + MOTID_PROJECT_VERSION + "\n");
}

TEST_F(AppTest, MissingOrUnknownSubcommandIsBadInput) {
  ExpectBadInput(Run({}), {"subcommand"});
  ExpectBadInput(Run({"frobnicate"}), {"frobnicate"});
}

TEST_F(AppTest, EvalSpherical5PrintsSixLinksAndTorques) {
  const RunResult r = Run({"eval", "--model", "spherical5", "--q", Join(SampleState(15, 0.3, 0.0)),
                           "--qd", Join(SampleState(15, 1.0, 1.0))});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLinesStartingWith(r.out, "link "), 6) << r.out;
  for (const char* name : {"link1", "link2", "link3", "link4", "link5", "tip"})
    EXPECT_NE(r.out.find("link " + std::string(name) + " "), std::string::npos) << name;
  for (const char* row :
       {"position", "rotation vector", "linear velocity", "angular velocity", "linear acceleration",
        "angular acceleration", "link force f_i", "joint force"})
    EXPECT_EQ(CountLinesStartingWith(r.out, "  " + std::string(row)), 6) << row;
  EXPECT_NE(r.out.find("joint torques tau"), std::string::npos) << r.out;
  EXPECT_EQ(CountLinesStartingWith(r.out, "  joint"), 6 + 5) << r.out;  // joint force + tau rows
  EXPECT_NE(r.err.find("spherical5"), std::string::npos) << "progress goes to stderr";
}

TEST_F(AppTest, WrongVectorSizeStatesExpectedSize) {
  ExpectBadInput(Run({"eval", "--model", "spherical5", "--q", "0.1,0.2"}),
                 {"--q", "expected 15", "got 2"});
  ExpectBadInput(Run({"eval", "--model", "serial7", "--qdd", "1,2,3,4,5,6,7,8"}),
                 {"--qdd", "expected 7", "got 8"});
}

TEST_F(AppTest, UnknownOptionIsBadInput) {
  ExpectBadInput(Run({"eval", "--model", "spherical5", "--frobnicate", "3"}), {"--frobnicate"});
}

TEST_F(AppTest, BadNumberIsBadInput) {
  ExpectBadInput(Run({"eval", "--model", "serial3", "--qd", "0.1,abc,0.3"}), {"--qd", "'abc'"});
  ExpectBadInput(Run({"eval", "--model", "serial3", "--q", "0.1,,0.3"}), {"--q", "item 2"});
  ExpectBadInput(Run({"eval", "--model", "serial3", "--q", "inf,0,0"}), {"--q", "finite"});
}

TEST_F(AppTest, UnknownModelOrFormatIsBadInput) {
  ExpectBadInput(Run({"eval", "--model", "octopus"}), {"--model", "octopus", "spherical5"});
  ExpectBadInput(Run({"eval", "--model", "serialx"}), {"--model", "serialx"});
  ExpectBadInput(Run({"eval", "--model", "random:5"}), {"--model", "random:N:SEED"});
  ExpectBadInput(Run({"eval"}), {"--model"});
  ExpectBadInput(Run({"eval", "--model", "serial2", "--format", "xml"}), {"--format", "xml"});
}

TEST_F(AppTest, NonFiniteResultsFailTheComputation) {
  // Finite inputs whose squares overflow: the velocity products of the dynamics become infinite.
  const RunResult r = Run({"eval", "--model", "serial2", "--qd", "1e200,1e200"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error: the dynamics produced non-finite values"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(AppTest, JsonTorquesMatchLibrary) {
  for (const std::string spec : {"spherical5", "serial7", "humanoid", "random:9:4"}) {
    SCOPED_TRACE(spec);
    const Model model = spec == "spherical5" ? MakeSpherical5Arm()
                        : spec == "serial7"  ? MakeSerialRevoluteChain(7)
                        : spec == "humanoid" ? MakeHumanoid()
                                             : MakeRandomTree(9, 4);
    const VectorX q = SampleState(model.nv(), 0.4, 0.3);
    const VectorX qd = SampleState(model.nv(), 1.2, 2.0);
    const VectorX qdd = SampleState(model.nv(), 2.5, 4.0);
    const RunResult r = Run({"eval", "--model", spec, "--q", Join(q), "--qd", Join(qd), "--qdd",
                             Join(qdd), "--format", "json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const YAML::Node json = YAML::Load(r.out);
    ASSERT_TRUE(json.IsMap());
    EXPECT_EQ(json["model"]["nv"].as<int>(), model.nv());
    ASSERT_EQ(json["links"].size(), static_cast<std::size_t>(model.num_links()));

    Data data(model);
    const VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, &data);
    const VectorX tau_app = ToVector(json["tau"]);
    ASSERT_EQ(tau_app.size(), tau.size());
    EXPECT_LE((tau_app - tau).lpNorm<Eigen::Infinity>(), 1e-12 * (1.0 + tau.norm()));

    // Per-joint torques, link forces and world motion agree with the library too.
    for (const YAML::Node& joint : json["joints"]) {
      const int link = model.FindJoint(joint["name"].as<std::string>());
      ASSERT_GE(link, 0);
      const VectorX expected = tau.segment(model.link(link).idx_v, model.link(link).nv);
      EXPECT_LE((ToVector(joint["tau"]) - expected).norm(), 1e-12 * (1.0 + expected.norm()));
    }
    Data kinematics(model);
    ComputeForwardKinematics(model, q, qd, qdd, &kinematics);
    for (int i = 0; i < model.num_links(); ++i) {
      const YAML::Node link = json["links"][i];
      EXPECT_EQ(link["name"].as<std::string>(), model.link(i).name);
      const WorldMotion w = GetWorldMotion(kinematics, i);
      EXPECT_LE((ToVector(link["position"]) - w.position).norm(), 1e-12);
      EXPECT_LE((ToVector(link["linear_velocity"]) - w.linear_velocity).norm(), 1e-10);
      EXPECT_LE((ToVector(link["angular_acceleration"]) - w.angular_acceleration).norm(), 1e-10);
      EXPECT_LE((ToVector(link["force"]) - data.f[i]).norm(), 1e-10 * (1.0 + data.f[i].norm()));
      EXPECT_LE((ToVector(link["joint_force"]) - data.f_joint[i]).norm(),
                1e-10 * (1.0 + data.f_joint[i].norm()));
    }
  }
}

TEST_F(AppTest, ZeroStateOfSpherical5ReachesStraightUp) {
  const RunResult r = Run({"eval", "--model", "spherical5", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  const YAML::Node tip = json["links"][5];
  EXPECT_EQ(tip["name"].as<std::string>(), "tip");
  EXPECT_LE((ToVector(tip["position"]) - Vector3(0, 0, 1)).norm(), 1e-12);
  EXPECT_LE(ToVector(json["tau"]).norm(), 1e-12);  // at rest and without gravity
}

TEST_F(AppTest, OutWritesEvalJsonAtomically) {
  const fs::path out = dir_ / "results" / "nested";
  const RunResult r =
      Run({"eval", "--model", "serial4", "--q", "0.1,0.2,0.3,0.4", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "eval.json"));
  EXPECT_NE(r.err.find("eval.json"), std::string::npos) << r.err;
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out)) ++files;
  EXPECT_EQ(files, 1) << "no temporary files are left behind";
  const YAML::Node json = YAML::LoadFile((out / "eval.json").string());
  EXPECT_EQ(json["model"]["name"].as<std::string>(), "serial4");
  EXPECT_EQ(ToVector(json["state"]["q"]), Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));

  // The file holds the same report as --format json.
  const RunResult j = Run({"eval", "--model", "serial4", "--q", "0.1,0.2,0.3,0.4", "--format",
                           "json", "--out", out.string()});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(j.out, ReadFile(out / "eval.json"));

  const fs::path file = WriteConfig("not_a_folder", "x");
  ExpectBadInput(Run({"eval", "--model", "serial4", "--out", file.string()}), {"--out"});
}

TEST_F(AppTest, ConfigFileWithCommandLineOverrides) {
  const fs::path config = WriteConfig("eval.yaml",
                                      "model: serial3\n"
                                      "q: [0.1, 0.2, 0.3]\n"
                                      "qd: [1, -2, 3]\n"
                                      "qdd: [0, 0, 1]\n"
                                      "format: json\n");
  const RunResult r = Run({"eval", config.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  EXPECT_EQ(ToVector(json["state"]["qd"]), Eigen::Vector3d(1, -2, 3));

  const Model model = MakeSerialRevoluteChain(3);
  Data data(model);
  const VectorX tau =
      ComputeInverseDynamics(model, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, -2, 3),
                             Eigen::Vector3d(0, 0, 1), &data);
  EXPECT_LE((ToVector(json["tau"]) - tau).norm(), 1e-12 * (1.0 + tau.norm()));

  const RunResult o = Run({"eval", config.string(), "--qd", "0,0,0", "--format", "json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(ToVector(YAML::Load(o.out)["state"]["qd"]), Eigen::Vector3d::Zero());
  EXPECT_EQ(ToVector(YAML::Load(o.out)["state"]["q"]), Eigen::Vector3d(0.1, 0.2, 0.3));

  const RunResult t = Run({"eval", config.string(), "--format", "table"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(CountLinesStartingWith(t.out, "link "), 3) << t.out;
}

TEST_F(AppTest, BadConfigFilesAreBadInput) {
  const std::string name = (dir_ / "c.yaml").string();
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nqq: [1, 2, 3]\n").string()}),
                 {name, "qq", "unknown key"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nq: [0.1, 0.2\n").string()}),
                 {name, "malformed YAML"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nq: [1, x, 3]\n").string()}),
                 {name, "q[1]", "'x'"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nq: [1, 2]\n").string()}),
                 {name, "q", "expected 3"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: squid\n").string()}),
                 {name, "model", "squid"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "- serial3\n").string()}), {name, "mapping"});
  ExpectBadInput(Run({"eval", (dir_ / "missing.yaml").string()}), {"missing.yaml"});
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

TEST_F(AppTest, JacobianJsonMatchesLibraryAndCsvHasNamedColumns) {
  const Model model = MakeHumanoid();
  const VectorX q = SampleState(model.nv(), 0.4, 0.3);
  const VectorX qd = SampleState(model.nv(), 1.2, 2.0);
  const VectorX qdd = SampleState(model.nv(), 2.5, 4.0);
  const RunResult r = Run({"jacobian", "--model", "humanoid", "--q", Join(q), "--qd", Join(qd),
                           "--qdd", Join(qdd), "--format", "json", "--out", (dir_ / "j").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  Data data(model);
  ComputeJacobianTerms(model, q, qd, qdd, JacobianTermsKind::kDynamics, &data);
  MatrixX expected(model.nv(), 3 * model.nv());
  GetTorqueJacobian(model, &data, JacobianVariables::kCoordinates, expected);
  ASSERT_EQ(json["matrix"].size(), static_cast<std::size_t>(model.nv()));
  for (int i = 0; i < model.nv(); ++i) {
    const VectorX row = ToVector(json["matrix"][i]);
    EXPECT_LE((row - expected.row(i).transpose()).norm(), 1e-12 * (1.0 + expected.norm()));
  }
  EXPECT_EQ(json["columns"][0].as<std::string>(), "q:root[0]");
  EXPECT_TRUE(fs::exists(dir_ / "j" / "jacobian.json"));

  const RunResult csv = Run({"jacobian", "--model", "serial3", "--of", "link-motion", "--link",
                             "link3", "--wrt", "tangent"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "row,theta:joint1,theta:joint2,theta:joint3,psi:joint1,psi:joint2,psi:joint3,"
            "psidot:joint1,psidot:joint2,psidot:joint3");
  EXPECT_EQ(CountLines(csv.out), 19);
}

TEST_F(AppTest, JacobianBadInput) {
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--of", "link-force"}), {"--link"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--of", "link-force", "--link", "x"}),
                 {"--link", "'x'"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--of", "speed"}), {"--of", "speed"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--wrt", "q"}), {"--wrt"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3", "--q", "1,2"}), {"--q", "3"});
  ExpectBadInput(Run({"jacobian", "--model", "missing.urdf"}), {"--model", "missing.urdf"});
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

TEST_F(AppTest, EvalAndJacobianReadUrdf) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const std::string urdf = (fs::path(root) / "data" / "models" / "arm6.urdf").string();
  const RunResult eval = Run({"eval", "--model", urdf, "--format", "json"});
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_EQ(YAML::Load(eval.out)["model"]["nv"].as<int>(), 6);
  const RunResult jac =
      Run({"jacobian", "--model", urdf, "--of", "link-motion", "--link", "tool0"});
  ASSERT_EQ(jac.exit_code, 0) << jac.err;
  EXPECT_EQ(CountLines(jac.out), 19);
  ExpectBadInput(Run({"eval", "--model", (dir_ / "none.urdf").string()}), {"--model", "none.urdf"});
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

TEST_F(AppTest, ConvertTrcCsvRoundTripAndBadInput) {
  MarkerTrajectories m;
  m.labels = {"RASI", "LASI"};
  m.rate = 100.0;
  m.time = VectorX::LinSpaced(5, 0.0, 0.04);
  m.positions = MatrixX::Random(5, 6);
  m.positions.row(2).segment<3>(3).setConstant(std::nan(""));  // a gap
  const fs::path trc = dir_ / "in.trc", csv = dir_ / "m.csv", back = dir_ / "back.trc";
  WriteTrc(trc, m);
  ASSERT_EQ(Run({"convert", trc.string(), csv.string(), "--units", "cm"}).exit_code, 0);
  const RunResult r = Run({"convert", csv.string(), back.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MarkerTrajectories b = ReadTrc(back);
  ASSERT_EQ(b.labels, m.labels);
  EXPECT_TRUE(b.IsMissing(2, 1));
  EXPECT_FALSE(b.IsMissing(2, 0));
  for (int f = 0; f < 5; ++f) {
    for (int k = 0; k < 2; ++k) {
      if (!m.IsMissing(f, k)) {
        EXPECT_LT((b.Position(f, k) - m.Position(f, k)).norm(), 1e-9);
      }
    }
  }
  ExpectBadInput(Run({"convert", (dir_ / "none.c3d").string(), trc.string()}), {"none.c3d"});
  ExpectBadInput(Run({"convert", trc.string(), (dir_ / "x.json").string()}), {"x.json"});
  ExpectBadInput(Run({"convert", trc.string(), csv.string(), "--units", "inch"}), {"--units"});
}

TEST_F(AppTest, ConvertC3dOfTheSharedWalkingTrial) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const char* shared = std::getenv("MOTID_SHARED");
  const fs::path c3d = (shared ? fs::path(shared) : fs::path(root) / ".." / "shared") / "data" /
                       "mocap" / "opensim-c3d-walking5" / "walking5.c3d";
  if (!fs::exists(c3d)) GTEST_SKIP() << "shared data file " << c3d << " not found";
  const fs::path trc = dir_ / "walking5.trc";
  const RunResult r = Run({"convert", c3d.string(), trc.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MarkerTrajectories m = ReadTrc(trc);
  EXPECT_EQ(m.num_frames(), 1103);
  EXPECT_EQ(m.num_markers(), 40);
  EXPECT_DOUBLE_EQ(m.rate, 250.0);
}

}  // namespace
}  // namespace motid

// ---- motid render ----

namespace motid {
namespace {

/// A decoded 8-bit RGB or RGBA PNG (other kinds are rejected), decoded here without any image
/// library so that the test does not trust the encoder it checks.
struct DecodedPng {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  ///< rows top to bottom, `channels` bytes per pixel
  std::array<int, 3> Rgb(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels;
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
  }
};

// Inflate (RFC 1951): stored, fixed and dynamic Huffman blocks.
class Inflater {
 public:
  explicit Inflater(const std::vector<std::uint8_t>& in, std::size_t pos) : in_(in), pos_(pos) {}

  std::vector<std::uint8_t> Run() {
    std::vector<std::uint8_t> out;
    for (bool last = false; !last;) {
      last = Bits(1) != 0;
      const int type = static_cast<int>(Bits(2));
      if (type == 0) {
        bit_count_ = 0;  // skip to the byte boundary
        if (pos_ + 4 > in_.size()) throw std::runtime_error("truncated stored block");
        const unsigned len = in_[pos_] | in_[pos_ + 1] << 8;
        const unsigned nlen = in_[pos_ + 2] | in_[pos_ + 3] << 8;
        if ((len ^ 0xffffu) != nlen) throw std::runtime_error("bad stored block length");
        pos_ += 4;
        if (pos_ + len > in_.size()) throw std::runtime_error("truncated stored block");
        out.insert(out.end(), in_.begin() + pos_, in_.begin() + pos_ + len);
        pos_ += len;
      } else if (type == 1) {
        std::vector<int> lengths(288 + 30);
        for (int s = 0; s < 288; ++s) lengths[s] = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
        for (int s = 0; s < 30; ++s) lengths[288 + s] = 5;
        Codes(Huffman(lengths, 0, 288), Huffman(lengths, 288, 30), &out);
      } else if (type == 2) {
        const int nlit = static_cast<int>(Bits(5)) + 257, ndist = static_cast<int>(Bits(5)) + 1;
        const int ncode = static_cast<int>(Bits(4)) + 4;
        static constexpr int kOrder[19] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                           11, 4,  12, 3, 13, 2, 14, 1, 15};
        std::vector<int> code_lengths(19, 0);
        for (int k = 0; k < ncode; ++k) code_lengths[kOrder[k]] = static_cast<int>(Bits(3));
        const Huffman code(code_lengths, 0, 19);
        std::vector<int> lengths;
        while (static_cast<int>(lengths.size()) < nlit + ndist) {
          const int sym = Decode(code);
          if (sym < 16) {
            lengths.push_back(sym);
            continue;
          }
          int repeat = 0, value = 0;
          if (sym == 16) {
            if (lengths.empty()) throw std::runtime_error("repeat without a length");
            value = lengths.back();
            repeat = 3 + static_cast<int>(Bits(2));
          } else {
            repeat = sym == 17 ? 3 + static_cast<int>(Bits(3)) : 11 + static_cast<int>(Bits(7));
          }
          lengths.insert(lengths.end(), repeat, value);
        }
        if (static_cast<int>(lengths.size()) != nlit + ndist)
          throw std::runtime_error("code lengths overrun");
        Codes(Huffman(lengths, 0, nlit), Huffman(lengths, nlit, ndist), &out);
      } else {
        throw std::runtime_error("invalid block type");
      }
    }
    return out;
  }
  std::size_t position() const { return pos_; }

 private:
  // Canonical Huffman code: number of codes per length and the symbols in code order.
  struct Huffman {
    std::vector<int> count = std::vector<int>(16, 0), symbols;
    Huffman(const std::vector<int>& lengths, int first, int n) {
      for (int s = 0; s < n; ++s) ++count[lengths[first + s]];
      count[0] = 0;
      std::vector<int> offset(16, 0);
      for (int len = 1; len < 15; ++len) offset[len + 1] = offset[len] + count[len];
      symbols.assign(n, 0);
      for (int s = 0; s < n; ++s)
        if (lengths[first + s] != 0) symbols[offset[lengths[first + s]]++] = s;
    }
  };

  unsigned Bits(int n) {
    unsigned value = 0;
    for (int k = 0; k < n; ++k) {
      if (bit_count_ == 0) {
        if (pos_ >= in_.size()) throw std::runtime_error("truncated deflate stream");
        byte_ = in_[pos_++];
        bit_count_ = 8;
      }
      value |= static_cast<unsigned>(byte_ & 1) << k;
      byte_ >>= 1;
      --bit_count_;
    }
    return value;
  }

  int Decode(const Huffman& h) {
    int code = 0, first = 0, index = 0;
    for (int len = 1; len < 16; ++len) {
      code |= static_cast<int>(Bits(1));
      const int count = h.count[len];
      if (code - first < count) return h.symbols[index + code - first];
      index += count;
      first = (first + count) << 1;
      code <<= 1;
    }
    throw std::runtime_error("invalid Huffman code");
  }

  void Codes(const Huffman& lit, const Huffman& dist, std::vector<std::uint8_t>* out) {
    static constexpr int kLenBase[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                         15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                         67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int kLenExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                          2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    static constexpr int kDistBase[30] = {
        1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
        193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
    static constexpr int kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                           6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
    for (;;) {
      const int sym = Decode(lit);
      if (sym < 256) {
        out->push_back(static_cast<std::uint8_t>(sym));
      } else if (sym == 256) {
        return;
      } else {
        if (sym - 257 >= 29) throw std::runtime_error("invalid length symbol");
        const int len = kLenBase[sym - 257] + static_cast<int>(Bits(kLenExtra[sym - 257]));
        const int d = Decode(dist);
        if (d >= 30) throw std::runtime_error("invalid distance symbol");
        const std::size_t back = kDistBase[d] + Bits(kDistExtra[d]);
        if (back > out->size()) throw std::runtime_error("distance too far back");
        for (int k = 0; k < len; ++k) out->push_back((*out)[out->size() - back]);
      }
    }
  }

  const std::vector<std::uint8_t>& in_;
  std::size_t pos_;
  unsigned byte_ = 0;
  int bit_count_ = 0;
};

std::uint32_t Crc32(const std::uint8_t* data, std::size_t n) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::uint32_t BigEndian32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

/// Decodes a PNG file: signature, chunk CRCs, IHDR, the zlib stream with its Adler-32, and the
/// scanline filters. Throws std::runtime_error on anything invalid.
DecodedPng DecodePng(const fs::path& path) {
  const std::string text = ReadFile(path);
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  static constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin()))
    throw std::runtime_error("not a PNG signature");
  DecodedPng png;
  std::vector<std::uint8_t> zdata;
  bool end = false;
  for (std::size_t pos = 8; !end;) {
    if (pos + 12 > bytes.size()) throw std::runtime_error("truncated chunk");
    const std::uint32_t length = BigEndian32(&bytes[pos]);
    if (pos + 12 + length > bytes.size()) throw std::runtime_error("truncated chunk data");
    const std::string type(bytes.begin() + pos + 4, bytes.begin() + pos + 8);
    const std::uint8_t* data = &bytes[pos + 8];
    if (Crc32(&bytes[pos + 4], length + 4) != BigEndian32(data + length))
      throw std::runtime_error("CRC mismatch in chunk " + type);
    if (type == "IHDR") {
      png.width = static_cast<int>(BigEndian32(data));
      png.height = static_cast<int>(BigEndian32(data + 4));
      if (data[8] != 8 || (data[9] != 2 && data[9] != 6) || data[12] != 0)
        throw std::runtime_error("not an 8-bit non-interlaced RGB(A) PNG");
      png.channels = data[9] == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      zdata.insert(zdata.end(), data, data + length);
    } else if (type == "IEND") {
      end = true;
    }
    pos += 12 + length;
  }
  if (png.width <= 0 || png.height <= 0 || zdata.size() < 6) throw std::runtime_error("no image");
  if ((zdata[0] & 0x0f) != 8 || (zdata[0] * 256 + zdata[1]) % 31 != 0 || (zdata[1] & 0x20))
    throw std::runtime_error("bad zlib header");
  Inflater inflater(zdata, 2);
  const std::vector<std::uint8_t> raw = inflater.Run();
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  if (inflater.position() + 4 > zdata.size() ||
      BigEndian32(&zdata[inflater.position()]) != (b << 16 | a))
    throw std::runtime_error("Adler-32 mismatch");
  const std::size_t stride = static_cast<std::size_t>(png.width) * png.channels;
  if (raw.size() != (stride + 1) * png.height) throw std::runtime_error("wrong image data size");
  png.pixels.assign(stride * png.height, 0);
  const int bpp = png.channels;
  for (int y = 0; y < png.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* row = &png.pixels[y * stride];
    const std::uint8_t* up = y > 0 ? row - stride : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int left = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
      const int above = up ? up[i] : 0;
      const int corner = up && i >= static_cast<std::size_t>(bpp) ? up[i - bpp] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predictor = left;
          break;
        case 2:
          predictor = above;
          break;
        case 3:
          predictor = (left + above) / 2;
          break;
        case 4: {
          const int p = left + above - corner;
          const int pa = std::abs(p - left), pb = std::abs(p - above), pc = std::abs(p - corner);
          predictor = pa <= pb && pa <= pc ? left : pb <= pc ? above : corner;
          break;
        }
        default:
          throw std::runtime_error("bad filter type");
      }
      row[i] = static_cast<std::uint8_t>(in[i] + predictor);
    }
  }
  return png;
}

/// Fraction of pixels that are not the white background.
double DrawnFraction(const DecodedPng& png) {
  int drawn = 0;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x) drawn += png.Rgb(x, y) != std::array<int, 3>{255, 255, 255};
  return static_cast<double>(drawn) / (png.width * png.height);
}

TEST_F(AppTest, RenderBuiltinModelToPngOfTheRequestedSize) {
  const fs::path png = dir_ / "humanoid.png";
  const VectorX q = SampleState(36, 0.3, 0.2);
  const RunResult r = Run({"render", "--model", "humanoid", "--q", Join(q), "--width", "320",
                           "--height", "200", "--output", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(png.string()), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(png));
  const DecodedPng image = DecodePng(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  // White background in the corner, a figure drawn in the middle.
  EXPECT_EQ(image.Rgb(319, 199), (std::array<int, 3>{255, 255, 255}));
  EXPECT_GT(DrawnFraction(image), 0.01);
  EXPECT_LT(DrawnFraction(image), 0.6);
  // The same picture from a config file, written to --out DIR/render.png.
  const fs::path config = WriteConfig(
      "render.yaml", "model: humanoid\nq: [" + Join(q) + "]\nwidth: 320\nheight: 200\n");
  const RunResult c = Run({"render", config.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const DecodedPng again = DecodePng(dir_ / "out" / "render.png");
  EXPECT_EQ(again.pixels, image.pixels);
  // Another camera gives another picture of the same size.
  ASSERT_EQ(Run({"render", config.string(), "--azimuth", "90", "--elevation", "-10", "--output",
                 (dir_ / "side.png").string()})
                .exit_code,
            0);
  const DecodedPng side = DecodePng(dir_ / "side.png");
  EXPECT_EQ(side.width, 320);
  EXPECT_NE(side.pixels, image.pixels);
}

TEST_F(AppTest, RenderSkeletonWithMarkersAndTrajectoryFrames) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const std::string urdf = (fs::path(root) / "data" / "models" / "gait2354.urdf").string();
  const std::string markers =
      (fs::path(root) / "data" / "models" / "gait2354_markers.yaml").string();
  const fs::path bare = dir_ / "bare.png", marked = dir_ / "marked.png";
  ASSERT_EQ(Run({"render", "--model", urdf, "--output", bare.string(), "--width", "200", "--height",
                 "300"})
                .exit_code,
            0);
  const RunResult r = Run({"render", "--model", urdf, "--markers", markers, "--output",
                           marked.string(), "--width", "200", "--height", "300"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DecodedPng a = DecodePng(bare), b = DecodePng(marked);
  EXPECT_EQ(b.width, 200);
  EXPECT_EQ(b.height, 300);
  EXPECT_GT(DrawnFraction(b), DrawnFraction(a));  // the 39 markers add dots

  // A three-row trajectory of serial3 (columns named by joint) to a folder of PNG frames.
  const fs::path csv = dir_ / "traj.csv";
  std::ofstream(csv) << "time,joint3,joint1,joint2\n0,0,0,0\n0.1,0.2,0.5,0.1\n0.2,0.4,1.0,0.2\n";
  const RunResult v = Run({"render", "--model", "serial3", "--trajectory", csv.string(), "--output",
                           (dir_ / "clip").string(), "--width", "64", "--height", "48"});
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const fs::path frames = dir_ / "clip_frames";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(frames))
    count += entry.path().extension() == ".png";
  EXPECT_EQ(count, 3);
  const DecodedPng first = DecodePng(frames / "frame_0000.png");
  const DecodedPng last = DecodePng(frames / "frame_0002.png");
  EXPECT_EQ(first.width, 64);
  EXPECT_EQ(first.height, 48);
  EXPECT_NE(first.pixels, last.pixels);
}

TEST_F(AppTest, RenderBadInputNamesTheKeyOrFile) {
  const std::string png = (dir_ / "x.png").string();
  ExpectBadInput(Run({"render", WriteConfig("bad.yaml", "model: humanoid\nzoom: 2\n").string(),
                      "--output", png}),
                 {"bad.yaml:2", "zoom"});
  ExpectBadInput(Run({"render", "--model", "humanoid", "--q", "1,2", "--output", png}),
                 {"--q", "expected 36"});
  ExpectBadInput(Run({"render", "--model", "humanoid", "--measured", (dir_ / "none.trc").string(),
                      "--output", png}),
                 {"--measured", "none.trc"});
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(AppTest, RenderMissingFilesAndBadSizesAreBadInput) {
  const std::string png = (dir_ / "x.png").string();
  ExpectBadInput(Run({"render", "--model", (dir_ / "none.urdf").string(), "--output", png}),
                 {"--model", "none.urdf"});
  ExpectBadInput(Run({"render", "--model", "serial3", "--trajectory", (dir_ / "none.csv").string(),
                      "--output", png}),
                 {"--trajectory", "none.csv"});
  ExpectBadInput(Run({"render", "--model", "humanoid", "--width", "10.5", "--output", png}),
                 {"--width"});
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(AppTest, RenderWithoutOutputOrCoordinateColumnIsBadInput) {
  const std::string png = (dir_ / "x.png").string();
  ExpectBadInput(Run({"render", "--model", "humanoid"}), {"--output"});
  const fs::path csv = dir_ / "short.csv";
  std::ofstream(csv) << "time,joint1,joint2\n0,0,0\n";
  ExpectBadInput(
      Run({"render", "--model", "serial3", "--trajectory", csv.string(), "--output", png}),
      {"short.csv", "joint3"});
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(AppTest, RenderPlotsTableColumnsOverTime) {
  const fs::path csv = dir_ / "angles.csv", png = dir_ / "plot.png";
  std::ofstream(csv) << "time,a,b,c\n0,0,1,5\n0.5,1,0,5\n1,0,-1,5\n";
  const RunResult r = Run({"render", "--plot", csv.string(), "--columns", "a,b", "--width", "400",
                           "--height", "250", "--output", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const DecodedPng image = DecodePng(png);
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 250);
  EXPECT_GT(DrawnFraction(image), 0.02);
  ExpectBadInput(Run({"render", "--plot", csv.string(), "--columns", "a,d", "--output",
                      (dir_ / "bad.png").string()}),
                 {"--columns", "'d'", "angles.csv"});
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

/// A small optimization: a 2-joint arm moves rest to rest so that joint1 passes 0.6 rad at
/// t = 0.5 s, with a torque limit on joint1 reached by continuation and a tip-height bound.
constexpr const char* kOptimizeConfig = R"(model: serial2
trajectory:
  num_bases: 14
  spacing: 0.1
  free_end_position: true
grid: {step: 0.005, coarse_step: 0.02}
terms:
  - {name: via, quantity: joint_position, joint: joint1, target: 0.6, time: 0.5, weight: 100}
  - {name: tau1, quantity: joint_torque, joint: joint1, limit: 0.04, continuation: [4, 2, 1]}
  - {name: effort, quantity: joint_acceleration, joints: [joint1, joint2], weight: 0.001}
solver:
  target_tolerance: 0.001
  penalty_margin: 0.0005
  progress_every: 1
output: {snapshots: 4}
)";

TEST_F(AppTest, OptimizeWritesTrajectorySummaryAndPictures) {
  const fs::path config = WriteConfig("opt.yaml", kOptimizeConfig);
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"optimize", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("motid optimize: solve 1/4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("iteration 1 cost"), std::string::npos) << r.err;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  for (const char* key :
       {"target_errors_m", "max_abs_tau_over_limit", "min_link_distance_m", "boundary_max_abs_qd",
        "boundary_max_abs_qdd", "iterations", "wall_time_s", "terms", "solves"})
    EXPECT_TRUE(s[key]) << key;
  EXPECT_TRUE(s["success"].as<bool>());
  EXPECT_EQ(s["solves"].size(), 4u);
  EXPECT_TRUE(s["min_link_distance_m"].IsNull());  // no distance terms
  EXPECT_GT(s["iterations"].as<int>(), 0);
  EXPECT_LE(s["max_abs_tau_over_limit"].as<double>(), 1.0);
  EXPECT_GT(s["max_abs_tau_over_limit"].as<double>(), 0.9);  // the limit is active
  EXPECT_LT(s["boundary_max_abs_qd"].as<double>(), 1e-12);
  EXPECT_LT(s["boundary_max_abs_qdd"].as<double>(), 1e-9);

  // The trajectory file: q, qd, qdd, tau per sample; the torques are those of inverse dynamics.
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time,q_joint1,q_joint2,qd_joint1,qd_joint2,qdd_joint1,qdd_joint2,tau_joint1,"
            "tau_joint2");
  const Model model = MakeSerialRevoluteChain(2);
  Data data(model);
  int rows = 0;
  double q_at_via = 0.0, max_tau_error = 0.0;
  for (std::string line; std::getline(csv, line); ++rows) {
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 9u) << line;
    const Eigen::Map<const VectorX> x(v.data() + 1, 8);
    ComputeInverseDynamics(model, x.segment(0, 2), x.segment(2, 2), x.segment(4, 2), &data);
    max_tau_error = std::max(max_tau_error, (data.tau - x.segment(6, 2)).cwiseAbs().maxCoeff());
    if (std::abs(v[0] - 0.5) < 1e-9) q_at_via = v[1];
  }
  EXPECT_EQ(rows, 201);  // 1 s at 5 ms
  EXPECT_LT(max_tau_error, 1e-9);
  EXPECT_NEAR(q_at_via, 0.6, 1e-3);
  EXPECT_EQ(s["target_errors_m"].size(), 0u);  // joint targets are not point targets
  for (const char* png : {"snapshots.png", "torques.png", "torque_joint1.png"}) {
    const std::string bytes = ReadFile(out / png);
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  EXPECT_TRUE(fs::exists(out / "coefficients.csv"));
}

TEST_F(AppTest, OptimizeFailsWithExitOneWhenItStopsShortAndSaysSo) {
  const fs::path config = WriteConfig("opt.yaml", kOptimizeConfig);
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"optimize", config.string(), "--out", out.string(), "--gradient",
                           "finite_difference", "--max-iterations", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("does not meet"), std::string::npos) << r.err;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_FALSE(s["success"].as<bool>());
  EXPECT_EQ(s["gradient"].as<std::string>(), "finite_difference");
}

TEST_F(AppTest, OptimizeBadConfigsNameTheKeyPath) {
  const std::string name = (dir_ / "c.yaml").string();
  const auto run = [&](const std::string& text) {
    return Run({"optimize", WriteConfig("c.yaml", text).string()});
  };
  const std::string head = "model: serial2\ntrajectory: {num_bases: 14}\n";
  ExpectBadInput(run(head + "terms:\n  - {quantity: joint_torque, joint: joint1, limt: 2}\n"),
                 {name + ":4", "terms[0].limt", "unknown key"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: torque, joint: joint1}\n"),
                 {name + ":4", "terms[0].quantity", "joint_torque"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: point_position, link: hand}\n"),
                 {"terms[0]", "'hand'", "link1"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: joint_torque, joint: joint1, limit: -1}\n"),
                 {"terms[0].limit", "> 0"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: joint_position, joint: joint1}\n"
                            "solver: {continuation_steps: {max_iterations: 1.5}}\n"),
                 {name + ":5", "solver.continuation_steps.max_iterations", "integer"});
  ExpectBadInput(run("model: serial2\ntrajectory: {degree: 4, num_bases: 3}\nterms: []\n"),
                 {name, "trajectory"});
  ExpectBadInput(run("model: serial2\ntrajectory: {spacing: 0.1}\n"), {name, "'terms'"});
  ExpectBadInput(Run({"optimize"}), {"CONFIG"});
}

}  // namespace
}  // namespace motid

// ---- motid identify ----

namespace motid {
namespace {

/// A logged run of a 3-joint arm with viscous and Coulomb friction, simulated by inverse dynamics
/// with torque noise, written as arm.urdf and run.csv (time, q:, qd:, tau: columns).
struct SimulatedIdentifyRun {
  Model model = MakeSerialRevoluteChain(3, 5);
  VectorX fv = Eigen::Vector3d(0.8, 0.5, 0.3);
  VectorX fc = Eigen::Vector3d(0.4, 0.3, 0.2);
  std::string header;
  std::vector<std::string> rows;

  SimulatedIdentifyRun(int samples, double amplitude, double noise) {
    const int nv = model.nv();
    std::string q_cols, qd_cols, tau_cols;
    for (int j = 0; j < nv; ++j) {
      const std::string& name = model.link(j).joint_name;
      q_cols += ",q:" + name;
      qd_cols += ",qd:" + name;
      tau_cols += ",tau:" + name;
    }
    header = "time" + q_cols + qd_cols + tau_cols;
    Data d(model);
    std::mt19937_64 rng(12);
    std::normal_distribution<double> n(0.0, noise);
    VectorX q(nv), qd(nv), qdd(nv);
    for (int k = 0; k < samples; ++k) {
      const double t = 0.01 * k;
      q.setZero();
      qd.setZero();
      qdd.setZero();
      for (int j = 0; j < nv; ++j)
        for (int l = 1; l <= 3; ++l) {
          const double w = 0.7 * l + 0.2 * j, a = amplitude / l, ph = 0.9 * j + 0.4 * l;
          q[j] += a * std::sin(w * t + ph);
          qd[j] += a * w * std::cos(w * t + ph);
          qdd[j] -= a * w * w * std::sin(w * t + ph);
        }
      VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, &d);
      for (int j = 0; j < nv; ++j)
        tau[j] += fv[j] * qd[j] + fc[j] * std::tanh(qd[j] / 0.01) + n(rng);
      std::ostringstream row;
      row.precision(17);
      row << t;
      for (const VectorX* v : {&q, &qd, &tau})
        for (int j = 0; j < nv; ++j) row << ',' << (*v)[j];
      rows.push_back(row.str());
    }
  }

  void Write(const fs::path& dir) const {
    WriteUrdf(model, (dir / "arm.urdf").string());
    std::ofstream out(dir / "run.csv");
    out << header << '\n';
    for (const std::string& r : rows) out << r << '\n';
  }
};

constexpr const char* kIdentifyConfig =
    "model: arm.urdf\n"
    "data: {layout: csv, file: run.csv}\n"
    "parameters: {friction: [viscous, coulomb], coulomb_velocity: 0.01}\n"
    "method: ols\n"
    "validation_fraction: 0.2\n";

TEST_F(AppTest, IdentifyRecoversFrictionAndTorquesOfASimulatedRun) {
  const SimulatedIdentifyRun run(1500, 0.8, 0.01);
  run.Write(dir_);
  const fs::path config = WriteConfig("identify.yaml", kIdentifyConfig);
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"identify", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  EXPECT_EQ(report["command"].as<std::string>(), "identify");
  EXPECT_LT(report["relative_error"].as<double>(), 0.01);
  EXPECT_GT(report["condition_number"].as<double>(), 1.0);
  ASSERT_EQ(report["validation_rms_per_joint"].size(), 3u);
  EXPECT_EQ(report["training_samples"].as<int>() + report["validation_samples"].as<int>(), 1500);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(report["rms_residual_per_joint"][j].as<double>(), 0.02) << j;
    EXPECT_LT(report["validation_rms_per_joint"][j].as<double>(), 0.03) << j;
  }
  // The friction coefficients are base parameters of their own: they come back within 3 sigma.
  int found = 0;
  for (const YAML::Node& b : report["base_parameters"]) {
    const std::string e = b["expression"].as<std::string>();
    for (int j = 0; j < 3; ++j) {
      const std::string joint = run.model.link(j).joint_name;
      for (const auto& [suffix, truth] : {std::pair{".fv", run.fv[j]}, std::pair{".fc", run.fc[j]}})
        if (e == joint + suffix) {
          ++found;
          EXPECT_NEAR(b["value"].as<double>(), truth, 3.0 * b["std_dev"].as<double>() + 1e-3) << e;
          EXPECT_LT(b["relative_std_percent"].as<double>(), 5.0) << e;
        }
    }
  }
  EXPECT_EQ(found, 6);
  for (const char* f : {"base_parameters.csv", "standard_parameters.csv", "identified.urdf",
                        "report.json", "torques.png", "validation_torques.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(ReadFile(out / "torques.png").substr(1, 3), "PNG");
  // The identified URDF reads back: the same tree with physically consistent inertias.
  const Model identified = ReadUrdf((out / "identified.urdf").string());
  EXPECT_EQ(identified.nv(), 3);
  EXPECT_NE(ReadFile(out / "base_parameters.csv").find("relative_std_percent"), std::string::npos);

  // The physically consistent estimate fits almost as well.
  const RunResult c =
      Run({"identify", config.string(), "--method", "consistent", "--out", out.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_LT(YAML::LoadFile((out / "report.json").string())["relative_error"].as<double>(), 0.02);
}

TEST_F(AppTest, IdentifyBadDataIsBadInput) {
  const SimulatedIdentifyRun run(400, 0.8, 0.01);
  run.Write(dir_);
  const fs::path config = WriteConfig("identify.yaml", kIdentifyConfig);
  const std::string csv = (dir_ / "run.csv").string();
  const auto write_csv = [&](const std::string& header, const std::vector<std::string>& rows) {
    std::ofstream out(csv);
    out << header << '\n';
    for (const std::string& row : rows) out << row << '\n';
  };

  std::vector<std::string> rows = run.rows;
  rows[7] = rows[7].substr(0, rows[7].rfind(',')) + ",nan";
  write_csv(run.header, rows);
  ExpectBadInput(Run({"identify", config.string()}), {"run.csv", "row 8", "NaN"});

  std::vector<std::string> extra = run.rows;
  for (std::string& row : extra) row += ",1";
  write_csv(run.header + ",foo", extra);
  ExpectBadInput(Run({"identify", config.string()}), {"run.csv", "unknown column 'foo'"});
}

TEST_F(AppTest, IdentifyShortOrStillDataIsBadInput) {
  const SimulatedIdentifyRun run(400, 0.8, 0.01);
  run.Write(dir_);
  const fs::path config = WriteConfig("identify.yaml", kIdentifyConfig);
  const std::string csv = (dir_ / "run.csv").string();
  const auto write_csv = [&](const std::string& header, const std::vector<std::string>& rows) {
    std::ofstream out(csv);
    out << header << '\n';
    for (const std::string& row : rows) out << row << '\n';
  };
  write_csv(run.header, std::vector<std::string>(run.rows.begin(), run.rows.begin() + 6));
  ExpectBadInput(Run({"identify", config.string()}), {"too short"});

  // Standing still: no velocity, so the friction columns are zero.
  const SimulatedIdentifyRun still(400, 0.0, 0.01);
  write_csv(still.header, still.rows);
  ExpectBadInput(Run({"identify", config.string()}), {"do not excite", "rank"});
}

TEST_F(AppTest, IdentifyBadConfigsAreBadInput) {
  const SimulatedIdentifyRun run(400, 0.8, 0.01);
  run.Write(dir_);

  // One file per quantity with different lengths.
  {
    std::ofstream q(dir_ / "q.txt"), tau(dir_ / "tau.txt");
    for (int k = 0; k < 50; ++k) q << "0.1 0.2 0.3\n";
    for (int k = 0; k < 49; ++k) tau << "1 2 3\n";
  }
  const fs::path tables =
      WriteConfig("tables.yaml",
                  "model: arm.urdf\ndata: {layout: tables, q: q.txt, tau: tau.txt, rate: 100}\n");
  ExpectBadInput(Run({"identify", tables.string()}), {"tau.txt", "49 samples", "50"});
  ExpectBadInput(Run({"identify",
                      WriteConfig("k.yaml", std::string(kIdentifyConfig) + "methd: x\n").string()}),
                 {"k.yaml", "methd", "unknown key"});
  ExpectBadInput(Run({"identify", WriteConfig("m.yaml", "model: nowhere.urdf\n").string()}),
                 {"m.yaml", "model", "no such file"});
}

TEST_F(AppTest, IdentifyWarnsOfPoorExcitationWithTheNumber) {
  SimulatedIdentifyRun(400, 0.8, 0.01).Write(dir_);
  const fs::path warn =
      WriteConfig("warn.yaml", std::string(kIdentifyConfig) + "condition_warning: 2\n");
  const RunResult w = Run({"identify", warn.string()});
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.err.find("warning: poor excitation: the condition number"), std::string::npos)
      << w.err;
}

TEST_F(AppTest, IdentifyTheStaubliTx40Run) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const char* shared = std::getenv("MOTID_SHARED");
  const fs::path data = (shared ? fs::path(shared) : fs::path(root) / ".." / "shared") / "data" /
                        "ident" / "staubli_tx40_figaroh" / "curr_data.csv";
  if (!fs::exists(data)) GTEST_SKIP() << "shared data file " << data << " not found";
  const fs::path out = dir_ / "tx40";
  const RunResult r =
      Run({"identify", (fs::path(root) / "data/examples/identify_tx40.yaml").string(), "--out",
           out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  // 7.5 s at 5 kHz, 20 samples trimmed at each end, every 20th kept.
  EXPECT_EQ(report["training_samples"].as<int>() + report["validation_samples"].as<int>(), 1874);
  EXPECT_LT(report["relative_error"].as<double>(), 0.1);
  EXPECT_LT(report["validation_relative_error"].as<double>(), 0.15);
  EXPECT_LT(report["condition_number"].as<double>(), 2000.0);
  // Viscous and Coulomb friction of joints 1-4 within 20 % of the values shipped with the data.
  const double fv[] = {8.05, 5.53, 1.97, 1.11}, fc[] = {7.14, 8.26, 6.34, 2.48};
  int found = 0;
  for (const YAML::Node& b : report["base_parameters"]) {
    const std::string e = b["expression"].as<std::string>();
    for (int j = 0; j < 4; ++j) {
      const std::string joint = "joint_" + std::to_string(j + 1);
      if (e == joint + ".fv") {
        EXPECT_NEAR(b["value"].as<double>(), fv[j], 0.2 * fv[j]) << e;
      }
      if (e == joint + ".fc") {
        EXPECT_NEAR(b["value"].as<double>(), fc[j], 0.2 * fc[j]) << e;
      }
      found += e == joint + ".fv" || e == joint + ".fc";
    }
  }
  EXPECT_EQ(found, 8);
}

TEST_F(AppTest, IdentifyTheFrankaPandaRun) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const char* shared = std::getenv("MOTID_SHARED");
  const fs::path data = (shared ? fs::path(shared) : fs::path(root) / ".." / "shared") / "data" /
                        "ident" / "panda_gaz2019_GPL3" / "exciting_traj_torques.txt";
  if (!fs::exists(data)) GTEST_SKIP() << "shared data file " << data << " not found";
  const fs::path out = dir_ / "panda";
  const RunResult r =
      Run({"identify", (fs::path(root) / "data/examples/identify_panda.yaml").string(), "--out",
           out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  // 43 dynamic coefficients and 21 friction parameters, as in the paper.
  EXPECT_EQ(report["num_base_parameters"].as<int>(), 64);
  // The paper reports a condition number of 121.88 and a relative error of 1.41 %.
  EXPECT_GT(report["condition_number"].as<double>(), 50.0);
  EXPECT_LT(report["condition_number"].as<double>(), 250.0);
  EXPECT_LT(report["relative_error"].as<double>(), 0.03);
  ASSERT_EQ(report["validation_rms_per_joint"].size(), 7u);
  for (int j = 0; j < 7; ++j) EXPECT_LT(report["validation_rms_per_joint"][j].as<double>(), 1.0);
}

}  // namespace
}  // namespace motid

// ---- motid calibrate ----

namespace motid {
namespace {

/// The bundled gait2354 skeleton walking on the spot: markers of the model at known poses, in
/// a y-up lab as OpenSim's TRC files, with gaps, written as static.trc and walk.trc.
struct SimulatedMocap {
  std::string root = std::getenv("MOTID_SOURCE_DIR") ? std::getenv("MOTID_SOURCE_DIR") : ".";
  std::string urdf = root + "/data/models/gait2354.urdf";
  std::string marker_yaml = root + "/data/models/gait2354_markers.yaml";
  Model model = ReadUrdf(urdf);
  MarkerSet markers = ReadMarkerSet(marker_yaml);
  int missing = 0;  ///< samples left out of walk.trc

  VectorX Pose(double t, double amplitude) const {
    VectorX q = VectorX::Zero(model.nv());
    const auto v = [&](const char* joint) { return model.link(model.FindJoint(joint)).idx_v; };
    q[v("ground_pelvis")] = 0.6 * t;                    // forward, along OpenSim's x
    q[v("ground_pelvis") + 1] = 0.93;                   // pelvis height (OpenSim's y)
    q[v("hip_r") + 2] = amplitude * std::sin(6.0 * t);  // flexion about z
    q[v("hip_l") + 2] = -amplitude * std::sin(6.0 * t);
    q[v("hip_r")] = 0.3 * amplitude * std::cos(5.0 * t);  // adduction about x
    q[v("knee_angle_r")] = -amplitude * (1.0 + std::sin(6.0 * t + 1.0));
    q[v("knee_angle_l")] = -amplitude * (1.0 - std::sin(6.0 * t + 1.0));
    q[v("ankle_angle_r")] = 0.5 * amplitude * std::sin(6.0 * t + 2.0);
    q[v("ankle_angle_l")] = -0.5 * amplitude * std::sin(6.0 * t + 2.0);
    q[v("back") + 2] = 0.2 * amplitude * std::sin(3.0 * t);
    return q;
  }

  void WriteTrial(const fs::path& path, int frames, double amplitude, bool gaps) {
    MarkerTrajectories trc;
    for (const Marker& m : markers.markers) trc.labels.push_back(m.name);
    trc.rate = 60.0;
    trc.time.resize(frames);
    trc.frame_numbers.resize(frames);
    trc.positions.resize(frames, 3 * markers.size());
    Data data(model);
    for (int f = 0; f < frames; ++f) {
      trc.time[f] = f / 60.0;
      trc.frame_numbers[f] = f + 1;
      ComputeForwardKinematics(model, Pose(trc.time[f], amplitude), &data);
      for (int m = 0; m < markers.size(); ++m) {
        const Transform& A = data.pose[model.FindLink(markers.markers[m].link)];
        const Vector3 w = A.p + A.R * markers.markers[m].offset;
        // World (z up) to lab (y up): the inverse of (x, y, z)_lab -> (x, -z, y)_world.
        trc.positions.block<1, 3>(f, 3 * m) = Vector3(w.x(), w.z(), -w.y()).transpose();
        if (gaps && (f + 3 * m) % 17 == 0) {
          trc.positions.block<1, 3>(f, 3 * m).setConstant(std::nan(""));
          ++missing;
        }
      }
    }
    WriteTrc(path, trc);
  }

  std::string Config(const std::string& extra = "") const {
    return "model: " + urdf + "\nmarker_set: " + marker_yaml +
           "\nlab_up: y\n"
           "static: {file: static.trc, calibration_frames: 3}\n"
           "motion: {file: walk.trc, calibration_frames: 6}\n"
           "coordinate_tasks:\n"
           "  subtalar_angle_r: {value: 0, weight: 1000}\n"
           "  subtalar_angle_l: {value: 0, weight: 1000}\n"
           "  mtp_angle_r: {value: 0, weight: 1000}\n"
           "  mtp_angle_l: {value: 0, weight: 1000}\n"
           "geometry:\n"
           "  scale: {mode: uniform, links: [pelvis, femur_r, femur_l, tibia_r, tibia_l], "
           "sigma: 0.2}\n"
           "  marker_offsets: {markers: all, bound: 0.05, sigma: 0.02}\n"
           "video: {every: 10, width: 320, height: 240}\n" +
           extra;
  }
};

TEST_F(AppTest, CalibrateASimulatedTrialRecoversTheModel) {
  SimulatedMocap mocap;
  mocap.WriteTrial(dir_ / "static.trc", 10, 0.0, false);
  mocap.WriteTrial(dir_ / "walk.trc", 40, 0.5, true);
  const fs::path config = WriteConfig("calibrate.yaml", mocap.Config());
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"calibrate", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mean frame RMS"), std::string::npos) << r.out;

  const YAML::Node summary = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(summary["frames"].as<int>(), 40);
  // Exact markers of the model itself: the fit is exact to the TRC's rounding (12 digits in mm).
  EXPECT_LT(summary["mean_frame_rms_m"].as<double>(), 1e-5);
  EXPECT_LT(summary["mean_frame_max_m"].as<double>(), 1e-5);
  EXPECT_GT(summary["ik_frames_per_second"].as<double>(), 0.0);
  EXPECT_GE(summary["calibration_wall_time_s"].as<double>(), 0.0);
  for (const char* link : {"pelvis", "femur_r", "tibia_l"}) {
    ASSERT_TRUE(summary["scale"][link]) << link;
    EXPECT_NEAR(summary["scale"][link][0].as<double>(), 1.0, 1e-4) << link;
  }

  // One row per frame and marker, blank where the marker is missing.
  const std::string markers_csv = ReadFile(out / "markers.csv");
  EXPECT_EQ(CountLines(markers_csv), 1 + 40 * mocap.markers.size());
  int blank = 0;
  std::istringstream lines(markers_csv);
  for (std::string line; std::getline(lines, line);) blank += !line.empty() && line.back() == ',';
  EXPECT_EQ(blank, mocap.missing);
  EXPECT_EQ(CountLines(ReadFile(out / "frames.csv")), 41);
  for (const char* file : {"model.urdf", "markers.yaml", "angles.mot", "angles.csv", "geometry.csv",
                           "marker_summary.csv", "residuals.png"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  bool video = false;
  for (const auto& entry : fs::directory_iterator(out))
    video = video || entry.path().filename().string().rfind("skeleton", 0) == 0;
  EXPECT_TRUE(video);

  // The calibrated model reads back, with the marker set, as a model of the same tree.
  const Model calibrated = ReadUrdf((out / "model.urdf").string());
  EXPECT_EQ(calibrated.nv(), mocap.model.nv());
  EXPECT_EQ(ReadMarkerSet(out / "markers.yaml").size(), mocap.markers.size());
}

TEST_F(AppTest, CalibrateBadInputIsNamed) {
  SimulatedMocap mocap;
  mocap.WriteTrial(dir_ / "static.trc", 3, 0.0, false);
  mocap.WriteTrial(dir_ / "walk.trc", 3, 0.5, false);
  ExpectBadInput(Run({"calibrate", WriteConfig("a.yaml", mocap.Config("colour: red\n")).string()}),
                 {"colour"});
  std::string c = mocap.Config();
  c.replace(c.find("walk.trc"), 8, "absent.trc");
  ExpectBadInput(Run({"calibrate", WriteConfig("b.yaml", c).string()}),
                 {"motion.file", "absent.trc"});
  c = mocap.Config();
  c.replace(c.find("calibration_frames: 6}"), 22,
            "calibration_frames: 6, marker_weights: {No.Such.Marker: 2}}");
  ExpectBadInput(Run({"calibrate", WriteConfig("c.yaml", c).string()}), {"No.Such.Marker"});
  ExpectBadInput(
      Run({"calibrate",
           WriteConfig("d.yaml", mocap.Config("marker_map: {RASI: R.ASIZ}\n")).string()}),
      {"marker_map", "R.ASIZ"});
  c = mocap.Config();
  c.replace(c.find("links: [pelvis"), 14, "links: [pelvic");
  ExpectBadInput(Run({"calibrate", WriteConfig("f.yaml", c).string()}),
                 {"geometry.scale.links", "pelvic"});
}

TEST_F(AppTest, CalibrateSubject01BeatsOpenSim) {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const char* shared = std::getenv("MOTID_SHARED");
  const fs::path data = (shared ? fs::path(shared) : fs::path(root) / ".." / "shared") / "data" /
                        "mocap" / "opensim-gait2354-subject01" / "subject01_walk1.trc";
  if (!fs::exists(data)) GTEST_SKIP() << "shared data file " << data << " not found";
  const fs::path out = dir_ / "subject01";
  // The first 12 frames of 0.4-1.6 s, calibrated on the static trial and those frames.
  const RunResult r =
      Run({"calibrate", (fs::path(root) / "data/examples/calibrate_subject01.yaml").string(),
           "--out", out.string(), "--frames", "12", "--no-video"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node summary = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(summary["frames"].as<int>(), 12);
  // OpenSim's Scale + IK on these frames: frame RMS 2.15-2.27 cm, lower body 1.17-1.43 cm
  // (reference/ik_marker_errors_recomputed.csv).
  EXPECT_LT(summary["mean_frame_rms_m"].as<double>(), 0.0215);
  EXPECT_LT(summary["mean_lower_body_rms_m"].as<double>(), 0.0117);
  EXPECT_EQ(summary["underdetermined_frames"].as<int>(), 0);
}

}  // namespace
}  // namespace motid

// ---- motid excite ----

namespace motid {
namespace {

constexpr const char* kExciteSerial3 = R"(model: serial3
parameters:
  friction: [viscous]
trajectory:
  kind: fourier
  duration: 4
  harmonics: 3
  start_position: [0.1, 0.2, 0.3]
limits:
  q_lower: -1.5
  q_upper: 1.5
  qd_max: 2
  tau_max: 80
criterion:
  kind: condition_number
  rate_hz: 10
solver:
  starts: 2
  max_iterations: 25
  initial_penalty: 1.0e+4
output:
  rate_hz: 50
  check_rate_hz: 100
)";

TEST_F(AppTest, ExciteSerial3BeatsRandomBaselineWithinLimits) {
  const fs::path config = WriteConfig("excite.yaml", kExciteSerial3);
  const fs::path out = dir_ / "excite";
  const RunResult r = Run({"excite", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("iteration"), std::string::npos);  // progress per iteration
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  for (const char* key : {"criterion", "condition_number", "worst_limit_margin", "wall_time_s",
                          "baseline_condition_number"})
    EXPECT_TRUE(report[key].IsDefined()) << key;
  EXPECT_GE(report["worst_limit_margin"].as<double>(), 0.0);
  EXPECT_LT(report["condition_number"].as<double>(),
            report["baseline_condition_number"].as<double>());
  EXPECT_LT(report["gradient"]["max_relative_difference"].as<double>(), 1e-4);
  // The sampled trajectory: time, then q, qd, qdd per joint, 4 s at 50 Hz, at rest at both ends,
  // within the velocity limit.
  std::istringstream csv(ReadFile(out / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time,q:", 0), 0u) << line;
  EXPECT_NE(line.find(",qd:"), std::string::npos);
  EXPECT_NE(line.find(",qdd:"), std::string::npos);
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 10u);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 201u);
  EXPECT_DOUBLE_EQ(rows[200][0], 4.0);
  EXPECT_NEAR(rows[0][2], 0.2, 1e-12);
  double max_qd = 0.0;
  for (const std::vector<double>& row : rows)
    for (int c = 4; c < 7; ++c) max_qd = std::max(max_qd, std::abs(row[c]));
  EXPECT_LE(max_qd, 2.0 + 1e-9);
  for (int c = 4; c < 10; ++c) {
    EXPECT_LT(std::abs(rows[0][c]), 1e-9);
    EXPECT_LT(std::abs(rows[200][c]), 1e-9);
  }
  for (const char* f :
       {"coefficients.yaml", "model_torques.csv", "positions.png", "velocities.png", "torques.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST_F(AppTest, ExciteBadInputNamesTheKey) {
  std::string c = kExciteSerial3;
  c.replace(c.find("kind: condition_number"), 22, "kind: condition");
  ExpectBadInput(Run({"excite", WriteConfig("a.yaml", c).string()}), {"criterion.kind"});
  c = kExciteSerial3;
  c.replace(c.find("harmonics: 3"), 12, "harmonic: 3");
  ExpectBadInput(Run({"excite", WriteConfig("b.yaml", c).string()}), {"trajectory.harmonic"});
  c = kExciteSerial3;
  c.replace(c.find("start_position: [0.1, 0.2, 0.3]"), 31, "start_position: [0.1, 0.2, 3]");
  ExpectBadInput(Run({"excite", WriteConfig("d.yaml", c).string()}),
                 {"trajectory.start_position", "outside"});
}

}  // namespace
}  // namespace motid
