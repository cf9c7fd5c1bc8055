// Atomic file writing (formats/atomic_file): the target holds either the old or the complete new
// content, and no temporary file is left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "polycrack/formats/atomic_file.hpp"
#include "support/temp_dir.hpp"

namespace polycrack {
namespace {

namespace fs = std::filesystem;

// prefix of this file's temporary directories
class TempDir : public testing::TempDir {
 public:
  explicit TempDir(const std::string& name) : testing::TempDir("io_atomic", name) {}
};

using testing::readText;

std::size_t fileCount(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(ioAtomicFile, WritesAndReplaces) {
  const TempDir scratch("replace");
  const fs::path& dir = scratch.path();
  const fs::path file = dir / "summary.json";
  writeFileAtomically(file, "first");
  EXPECT_EQ(readText(file), "first");
  const std::string binary("a\0b\n\xff", 5);
  writeFileAtomically(file, binary);
  EXPECT_EQ(readText(file), binary);
  writeFileAtomically(file, "");
  EXPECT_EQ(readText(file), "");
  EXPECT_EQ(fileCount(dir), 1u);
}

TEST(ioAtomicFile, FailureNamesThePathAndLeavesNothing) {
  const TempDir scratch("failure");
  const fs::path& dir = scratch.path();
  const fs::path file = dir / "no_such_dir" / "series.csv";
  try {
    writeFileAtomically(file, "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("cannot write '" + file.string() + "'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("No such file or directory"), std::string::npos) << error.what();
  }
  // A directory in the place of the target: the rename fails, the temporary file is removed.
  fs::create_directories(dir / "frame.vtp" / "inside");
  EXPECT_THROW(writeFileAtomically(dir / "frame.vtp", "x"), std::runtime_error);
  EXPECT_EQ(fileCount(dir), 1u);  // only the directory frame.vtp; no_such_dir was never created
  EXPECT_TRUE(fs::is_directory(dir / "frame.vtp" / "inside"));
}

TEST(ioAtomicFile, StreamingWriterCommitsOrLeavesTheOldFile) {
  const TempDir scratch("stream");
  const fs::path& dir = scratch.path();
  const fs::path file = dir / "frame.vtp";
  writeFileAtomically(file, "old");
  {
    AtomicFileWriter writer(file);
    writer.write("new ");
    writer.write("content");
    EXPECT_EQ(readText(file), "old");  // nothing visible before the commit
    EXPECT_EQ(fileCount(dir), 2u);     // the target and the temporary file
    // destroyed without commit: as if the run had stopped mid-write
  }
  EXPECT_EQ(readText(file), "old");
  EXPECT_EQ(fileCount(dir), 1u);
  AtomicFileWriter writer(file);
  writer.write("new ");
  writer.write("content");
  writer.commit();
  EXPECT_EQ(readText(file), "new content");
  EXPECT_EQ(fileCount(dir), 1u);
  EXPECT_THROW(writer.write("more"), std::runtime_error);
}

}  // namespace
}  // namespace polycrack
