#include "app_runner.h"

#include "motid/testing/shared_data.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace motid::testing {

namespace fs = std::filesystem;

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

std::string SourceDir() {
  const char* root = std::getenv("MOTID_SOURCE_DIR");
  return root ? root : ".";
}

std::optional<fs::path> SharedDataFile(const std::string& relative) { return SharedPath(relative); }

void AppTest::SetUp() {
  std::string pattern = (fs::temp_directory_path() / "motid_app_test_XXXXXX").string();
  ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
  dir_ = pattern;
}

void AppTest::TearDown() { fs::remove_all(dir_); }

RunResult AppTest::Run(const std::vector<std::string>& args) {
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

fs::path AppTest::WriteConfig(const std::string& name, const std::string& text) {
  const fs::path path = dir_ / name;
  std::ofstream(path) << text;
  return path;
}

void AppTest::ExpectBadInput(const RunResult& r, std::initializer_list<std::string> words) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  for (const std::string& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace motid::testing
