// App tests of the bad-input contract across subcommands (docs/robustness.md): command-line
// values checked as the config's keys are, sizes bounded up front, one exit code for an output
// folder that cannot be written, signals that leave no temporary files, a closed stdout.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "app_runner.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kExcite = R"(model: serial3
trajectory: {kind: fourier, duration: 4, harmonics: 3}
limits: {q_lower: -1.5, q_upper: 1.5, qd_max: 2, tau_max: 80}
solver: {starts: 2, max_iterations: 25}
)";

constexpr const char* kOptimize = R"(model: serial2
trajectory: {num_bases: 14, spacing: 0.1}
grid: {step: 0.01}
terms:
  - {quantity: joint_position, joint: joint1, target: 0.6, time: 0.5, weight: 100}
)";

// The files of `dir` whose names hold ".tmp-" (temporary files of unfinished outputs).
std::vector<std::string> TemporaryFilesIn(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      found.push_back(entry.path().string());
  return found;
}

// Starts motid with `args`, stdout and stderr to /dev/null unless `stdout_fd` >= 0.
pid_t Start(const std::vector<std::string>& args, int stdout_fd = -1) {
  std::vector<std::string> storage = {MOTID_APP_PATH};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null < 0 || ::dup2(stdout_fd >= 0 ? stdout_fd : null, 1) < 0 || ::dup2(null, 2) < 0)
      ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

TEST_F(AppTest, ThreadCountsAreBoundedInEverySubcommand) {
  const fs::path excite = WriteConfig("e.yaml", std::string(kExcite));
  ExpectBadInput(Run({"excite", excite.string(), "--threads", "100000"}),
                 {"--threads", "[0, 1024]", "100000"});
  const fs::path excite_key = WriteConfig(
      "e2.yaml",
      "model: serial3\ntrajectory: {kind: fourier, duration: 4, harmonics: 3}\nlimits: {q_lower: "
      "-1.5, q_upper: 1.5}\nsolver: {threads: 100000}\n");
  ExpectBadInput(Run({"excite", excite_key.string()}),
                 {"e2.yaml:4", "solver.threads", "[0, 1024]"});
  const fs::path optimize = WriteConfig("o.yaml", kOptimize);
  ExpectBadInput(Run({"optimize", optimize.string(), "--threads", "100000"}),
                 {"--threads", "[0, 1024]"});
  ExpectBadInput(Run({"optimize", optimize.string(), "--threads", "-2"}),
                 {"--threads", "[0, 1024]", "-2"});
}

TEST_F(AppTest, CommandLineValuesGetTheChecksOfTheirKeys) {
  const fs::path excite = WriteConfig("e.yaml", kExcite);
  ExpectBadInput(Run({"excite", excite.string(), "--starts", "-3"}), {"--starts", "-3"});
  ExpectBadInput(Run({"excite", excite.string(), "--seed", "-1"}), {"--seed", ">= 0"});
  ExpectBadInput(Run({"excite", excite.string(), "--max-iterations", "-7"}),
                 {"--max-iterations", "-7"});
  ExpectBadInput(Run({"excite", excite.string(), "--starts", "two"}), {"--starts", "two"});
  const fs::path optimize = WriteConfig("o.yaml", kOptimize);
  ExpectBadInput(Run({"optimize", optimize.string(), "--max-iterations", "-7"}),
                 {"--max-iterations", "-7"});
  ExpectBadInput(Run({"optimize", dir_.string()}), {"is a folder, not a config file"});
  const fs::path repeated = WriteConfig("r.yaml", std::string(kOptimize) + "model: serial3\n");
  ExpectBadInput(Run({"optimize", repeated.string()}),
                 {"r.yaml:6: duplicate key 'model' (first at", "r.yaml:1)"});
}

TEST_F(AppTest, SizesTheInputControlsAreBoundedUpFront) {
  ExpectBadInput(Run({"jacobian", "--model", "serial100000"}), {"--model", "[1, 10000]"});
  ExpectBadInput(Run({"eval", "--model", "random:100000:1"}), {"--model", "[1, 10000]"});
  ExpectBadInput(Run({"jacobian", "--model", "serial3000"}),
                 {"--of torque", "2.7e+07 entries", "bound of 1e+07", "--of torque-row"});
  const fs::path excite =
      WriteConfig("e.yaml", std::string(kExcite) + "output: {check_rate_hz: 1e12}\n");
  const fs::path out = dir_ / "out";
  ExpectBadInput(Run({"excite", excite.string(), "--out", out.string()}),
                 {"e.yaml:5: output.check_rate_hz", "bound of 1e+06 samples"});
  EXPECT_FALSE(fs::exists(out));  // checked before anything was written
}

// A large but legitimate model is not bad input: a 10,000-link chain runs, row by row.
TEST_F(AppTest, ATenThousandLinkModelRuns) {
  const RunResult r = Run({"jacobian", "--model", "serial10000", "--of", "torque-row", "--link",
                           "link5000", "--format", "json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("nv = 10000"), std::string::npos) << r.err;  // the progress line
}

TEST_F(AppTest, AnOutputFolderThatCannotBeWrittenIsExit2InEverySubcommand) {
  const fs::path blocker = WriteConfig("file", "not a folder\n");
  const std::string out = (blocker / "out").string();  // a folder inside a file
  ExpectBadInput(Run({"eval", "--model", "serial2", "--out", out}), {"--out", "cannot create"});
  ExpectBadInput(Run({"jacobian", "--model", "serial2", "--out", out}), {"--out"});
  const fs::path optimize = WriteConfig("o.yaml", kOptimize);
  ExpectBadInput(Run({"optimize", optimize.string(), "--out", out}), {"--out"});
  const fs::path csv = WriteConfig("t.csv", "time,a\n0,1\n1,2\n");
  ExpectBadInput(Run({"convert", csv.string(), (blocker / "x" / "t.mot").string()}),
                 {"OUT", "cannot create"});
}

TEST_F(AppTest, ConvertCreatesAMissingOutputFolder) {
  const fs::path csv = WriteConfig("t.csv", "time,a\n0,1\n1,2\n");
  const fs::path out = dir_ / "new" / "folder" / "t.mot";
  const RunResult r = Run({"convert", csv.string(), out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
}

// `motid eval ... --out D | head`: a closed stdout must not cost the files of --out.
TEST_F(AppTest, AClosedStdoutDoesNotLoseTheOutputFiles) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);  // nobody will ever read: every write to fds[1] fails with EPIPE
  const fs::path out = dir_ / "out";
  const pid_t pid =
      Start({"eval", "--model", "serial3", "--format", "json", "--out", out.string()}, fds[1]);
  ::close(fds[1]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_TRUE(fs::exists(out / "eval.json"));
}

// SIGTERM and SIGINT end a run with 128 + signal and leave no temporary file behind.
TEST_F(AppTest, TerminatingSignalsExitCleanly) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path config = WriteConfig(
        "long.yaml",
        "model: serial3\ntrajectory: {kind: fourier, duration: 4, harmonics: 3}\nlimits: "
        "{q_lower: -1.5, q_upper: 1.5}\nsolver: {starts: 50, max_iterations: 5000}\n");
    const fs::path out = dir_ / std::string("out").append(std::to_string(sig));
    const pid_t pid = Start({"excite", config.string(), "--out", out.string()});
    // The output folder appears once the request is read, long after main installed the
    // handlers; a loaded machine may take a while to get there.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(out) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(pid, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    EXPECT_TRUE(TemporaryFilesIn(out).empty());
  }
}

}  // namespace
}  // namespace motid::testing
