#include "localizer/common/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "localizer/common/input_error.h"
#include "tests/test_support/temp_dir.h"

namespace simloc {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:

  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  int FilesInDir() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
    return n;
  }

  simloc::test_support::ScopedTempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(AtomicFileTest, CommitPutsTheBytesUnderTheFinalNameAndLeavesNoTemporary) {
  const fs::path path = dir_ / "out.bin";
  {
    AtomicFile file(path);
    file.out() << "head";
    file.Put<uint32_t>(0x01020304u);
    EXPECT_FALSE(fs::exists(path)) << "the final name must not appear before Commit()";
    EXPECT_TRUE(fs::exists(file.temp_path()));
    file.Commit();
    EXPECT_TRUE(file.committed());
  }
  EXPECT_EQ(Read(path), std::string("head\x04\x03\x02\x01", 8));
  EXPECT_EQ(FilesInDir(), 1);
}

TEST_F(AtomicFileTest, AnExceptionBeforeCommitLeavesTheOldFileIntactAndNoTemporary) {
  const fs::path path = dir_ / "metrics.json";
  WriteFileAtomically(path, "old\n");
  fs::path tmp;
  try {
    AtomicFile file(path);
    tmp = file.temp_path();
    file.out() << "new, half written";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(tmp.empty());
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_EQ(Read(path), "old\n");
  EXPECT_EQ(FilesInDir(), 1);
}

TEST_F(AtomicFileTest, CommitReplacesAnExistingFile) {
  const fs::path path = dir_ / "a.txt";
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second");
  EXPECT_EQ(Read(path), "second");
  EXPECT_EQ(FilesInDir(), 1);
}

TEST_F(AtomicFileTest, TwoWritersOfOneFileGetDifferentTemporariesAndTheLastCommitWins) {
  const fs::path path = dir_ / "map.bin";
  AtomicFile a(path), b(path);
  EXPECT_NE(a.temp_path(), b.temp_path());
  a.out() << "from a";
  b.out() << "from b";
  a.Commit();
  EXPECT_EQ(Read(path), "from a");
  b.Commit();
  EXPECT_EQ(Read(path), "from b");
  EXPECT_EQ(FilesInDir(), 1);
}

TEST_F(AtomicFileTest, TemporaryNamesAreUniqueAndStayBesideTheFile) {
  std::set<fs::path> names;
  for (int i = 0; i < 100; ++i) names.insert(UniqueTempPath(dir_ / "x.png"));
  EXPECT_EQ(names.size(), 100u);
  const fs::path plain = UniqueTempPath(dir_ / "x.png");
  EXPECT_EQ(plain.parent_path(), dir_);
  EXPECT_NE(plain.extension(), ".png") << "a glob for *.png must not pick up a temporary";
  const fs::path kept = UniqueTempPath(dir_ / "x.png", /*keep_extension=*/true);
  EXPECT_EQ(kept.parent_path(), dir_);
  EXPECT_EQ(kept.extension(), ".png");
  EXPECT_EQ(kept.filename().string().rfind("x.tmp.", 0), 0u) << kept;
}

TEST_F(AtomicFileTest, AMissingFolderIsAnInputErrorNamingTheFileAndKey) {
  const fs::path path = dir_ / "no_such_folder" / "out.txt";
  try {
    AtomicFile file(path, "--out");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(e.reason().find("cannot open"), std::string::npos) << e.reason();
  }
}

TEST_F(AtomicFileTest, AFailedRenameRemovesTheTemporaryAndThrows) {
  // The final path is a non-empty folder, so rename() must fail.
  const fs::path path = dir_ / "taken";
  fs::create_directories(path / "inside");
  AtomicFile file(path, "--out");
  const fs::path tmp = file.temp_path();
  file.out() << "x";
  EXPECT_THROW(file.Commit(), InputError);
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_TRUE(fs::is_directory(path / "inside"));
}

}  // namespace
}  // namespace simloc
