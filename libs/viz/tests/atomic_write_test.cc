// Atomic replacement of files (src/atomic_write.h).
#include "atomic_write.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "motid/core/error.h"
#include "test_util.h"

namespace motid::internal {
namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int CountEntries(const std::filesystem::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

TEST(AtomicWrite, ReplacesTheFileAndLeavesNoTemporary) {
  const std::filesystem::path folder = viz_testing::ScratchFolder();
  const std::filesystem::path path = folder / "a.bin";
  WriteBytesAtomically(path, "first");
  WriteBytesAtomically(path, std::string("sec\0nd", 6));
  EXPECT_EQ(Slurp(path), std::string("sec\0nd", 6));
  EXPECT_EQ(CountEntries(folder), 1);
}

TEST(AtomicWrite, TemporaryNamesKeepTheExtensionAndDiffer) {
  const std::filesystem::path a = TemporarySibling("out/clip.mp4");
  const std::filesystem::path b = TemporarySibling("out/clip.mp4");
  EXPECT_EQ(a.parent_path(), "out");
  EXPECT_EQ(a.extension(), ".mp4");
  EXPECT_NE(a, b);
}

TEST(AtomicWrite, MissingFolderThrowsNamingThePath) {
  const std::filesystem::path path = viz_testing::ScratchFolder() / "missing" / "a.png";
  try {
    WriteBytesAtomically(path, "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motid::internal
