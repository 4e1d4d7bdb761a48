#include "motid/core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <cerrno>
#include <csignal>
#include <cstdlib>

#include <unistd.h>

#include "motid/core/error.h"
#include "motid/core/temporary_files.h"

namespace motid {
namespace {

// A fresh empty folder, removed with its contents when the object goes.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "motid_core_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int CountEntries(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReplaces) {
  ScratchDir dir;
  const auto path = dir / "out.txt";
  WriteFileAtomically(path, "first");
  EXPECT_EQ(Slurp(path), "first");
  WriteFileAtomically(path, [](std::ostream& out) { out << "second " << 2; });
  EXPECT_EQ(Slurp(path), "second 2");
  EXPECT_EQ(CountEntries(dir.path()), 1) << "no temporary file may be left behind";
  const std::string binary("a\0b\r\n", 5);
  WriteFileAtomically(path, binary);
  EXPECT_EQ(Slurp(path), binary);
}

TEST(AtomicFile, FailedWriterLeavesOldContents) {
  ScratchDir dir;
  const auto path = dir / "keep.txt";
  WriteFileAtomically(path, "old");
  EXPECT_THROW(WriteFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << "partial";
                                     throw std::runtime_error("formatting failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(Slurp(path), "old");
  EXPECT_EQ(CountEntries(dir.path()), 1);
}

TEST(AtomicFile, MissingFolderIsAnError) {
  ScratchDir dir;
  const auto path = dir / "no" / "such" / "file.txt";
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(WriteFileAtomically(std::filesystem::path(), "x"), Error);
}

TEST(AtomicFile, TemporaryNamesKeepTheExtensionAndDiffer) {
  const std::filesystem::path a = TemporarySibling("out/clip.mp4");
  const std::filesystem::path b = TemporarySibling("out/clip.mp4");
  EXPECT_EQ(a.parent_path(), "out");
  EXPECT_EQ(a.extension(), ".mp4");
  EXPECT_NE(a, b);
}

TEST(AtomicFile, FailuresToWriteAreComputationErrorsAndBadNamesBadInput) {
  ScratchDir dir;
  try {
    WriteFileAtomically(dir / "missing" / "a.png", "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.tier(), ErrorTier::kComputationFailed) << e.what();
  }
  try {
    WriteFileAtomically(std::filesystem::path(), "x");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.tier(), ErrorTier::kBadInput) << e.what();
  }
  // ReplaceFile removes what it could not move.
  const std::filesystem::path from = dir / "from.txt";
  WriteFileAtomically(from, "y");
  EXPECT_THROW(ReplaceFile(from, dir / "missing" / "to.txt"), ComputationError);
  EXPECT_FALSE(std::filesystem::exists(from));
}

// ---- the registry of temporary files and the signal handlers ----

TEST(TemporaryFiles, AtomicWritesLeaveTheRegistryEmpty) {
  ScratchDir dir;
  const int before = NumTemporaryFiles();
  WriteFileAtomically(dir / "a.txt", "contents");
  EXPECT_EQ(NumTemporaryFiles(), before);
  EXPECT_THROW(WriteFileAtomically(dir / "missing" / "b.txt", "x"), ComputationError);
  EXPECT_EQ(NumTemporaryFiles(), before);
}

TEST(TemporaryFiles, RegisteredFilesAreRemovedAndForgotten) {
  ScratchDir dir;
  const std::filesystem::path a = dir / ".a.tmp", b = dir / ".b.tmp";
  std::ofstream(a) << "a";
  std::ofstream(b) << "b";
  const int before = NumTemporaryFiles();
  {
    const TemporaryFileGuard guard_a(a);
    ASSERT_TRUE(RegisterTemporaryFile(b));
    EXPECT_EQ(NumTemporaryFiles(), before + 2);
    UnregisterTemporaryFile(b);
    EXPECT_EQ(NumTemporaryFiles(), before + 1);
    RemoveTemporaryFiles();
    EXPECT_FALSE(std::filesystem::exists(a));
    EXPECT_TRUE(std::filesystem::exists(b));  // forgotten: kept
  }
  EXPECT_EQ(NumTemporaryFiles(), before);
}

TEST(TemporaryFiles, AFullRegistryRefusesAndKeepsWorking) {
  ScratchDir dir;
  std::vector<std::filesystem::path> names;
  const int before = NumTemporaryFiles();
  int registered = 0;
  for (int i = 0; i < 100; ++i) {
    names.push_back(dir / std::string("f").append(std::to_string(i)));
    registered += RegisterTemporaryFile(names.back()) ? 1 : 0;
  }
  EXPECT_EQ(registered, 64 - before);
  for (const auto& name : names) UnregisterTemporaryFile(name);
  EXPECT_EQ(NumTemporaryFiles(), before);
}

// A terminating signal removes the registered files and exits with 128 + the signal number.
TEST(TemporaryFilesDeathTest, SigtermRemovesTemporaryFilesAndExits143) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  ScratchDir dir;
  const std::filesystem::path tmp = dir / ".out.tmp-1-0.mp4";
  EXPECT_EXIT(
      {
        InstallSignalHandlers();
        std::ofstream(tmp) << "half a video";
        RegisterTemporaryFile(tmp);
        std::raise(SIGTERM);
      },
      ::testing::ExitedWithCode(128 + SIGTERM), "");
  EXPECT_FALSE(std::filesystem::exists(tmp));
  EXPECT_EXIT(
      {
        InstallSignalHandlers();
        std::raise(SIGINT);
      },
      ::testing::ExitedWithCode(128 + SIGINT), "");
}

// SIGPIPE is ignored: writing to a pipe nobody reads fails with EPIPE instead of killing.
TEST(TemporaryFilesDeathTest, SigpipeIsIgnored) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        InstallSignalHandlers();
        int fds[2];
        if (::pipe(fds) != 0) std::_Exit(3);
        ::close(fds[0]);
        const bool failed = ::write(fds[1], "x", 1) < 0 && errno == EPIPE;
        std::_Exit(failed ? 7 : 4);
      },
      ::testing::ExitedWithCode(7), "");
}

}  // namespace
}  // namespace motid
