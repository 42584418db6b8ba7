// OutputFolder: a used --out folder is refused without --force and cleared with it; the INCOMPLETE marker is
// there from the first write to the last, so a killed run leaves a folder that loaders refuse (issue 14).
#include "sim/recording/output_folder.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "localizer/common/input_error.h"
#include "sim/recording/dataset_loader.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

void Touch(const std::filesystem::path& file) { std::ofstream(file) << "x\n"; }

TEST(OutputFolderTest, NewAndEmptyFoldersAreMarkedUntilComplete) {
  const test_support::ScopedTempDir tmp;
  const OutputFolder a = OutputFolder::Prepare(tmp / "new" / "run", false, "test");
  EXPECT_TRUE(IsIncompleteFolder(tmp / "new" / "run"));
  EXPECT_THROW(RequireCompleteFolder(tmp / "new" / "run", "run"), InputError);
  a.MarkComplete();
  EXPECT_FALSE(IsIncompleteFolder(tmp / "new" / "run"));
  EXPECT_NO_THROW(RequireCompleteFolder(tmp / "new" / "run", "run"));
  std::filesystem::create_directories(tmp / "empty");
  EXPECT_NO_THROW(OutputFolder::Prepare(tmp / "empty", false, "test"));
}

TEST(OutputFolderTest, AUsedFolderIsRefusedWithoutForceAndClearedWithIt) {
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path dir = tmp / "run";
  std::filesystem::create_directories(dir / "camera");
  Touch(dir / "points.ply");
  Touch(dir / "camera" / "000006.png");
  Touch(dir / "simloc.log");
  try {
    OutputFolder::Prepare(dir, false, "test");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_NE(e.reason().find("--force"), std::string::npos) << e.reason();
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "points.ply"));  // refused: untouched
  EXPECT_FALSE(IsIncompleteFolder(dir));
  const OutputFolder f = OutputFolder::Prepare(dir, true, "test");
  EXPECT_FALSE(std::filesystem::exists(dir / "points.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir / "camera"));
  EXPECT_TRUE(std::filesystem::exists(dir / "simloc.log"));  // a sweep's log of this very run stays
  EXPECT_TRUE(IsIncompleteFolder(dir));
}

TEST(OutputFolderTest, OnlyLogsDoNotMakeAFolderUsed) {
  const test_support::ScopedTempDir tmp;
  std::filesystem::create_directories(tmp / "run");
  Touch(tmp / "run" / "simloc.log");
  EXPECT_NO_THROW(OutputFolder::Prepare(tmp / "run", false, "test"));
  Touch(tmp / "file");
  EXPECT_THROW(OutputFolder::Prepare(tmp / "file", true, "test"), InputError);  // not a folder
}

TEST(OutputFolderTest, AnIncompleteDatasetIsRefusedByTheLoader) {
  const test_support::ScopedTempDir tmp;
  const OutputFolder f = OutputFolder::Prepare(tmp / "ds", false, "test");
  Touch(tmp / "ds" / "meta.yaml");
  try {
    LoadDataset(tmp / "ds");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("incomplete"), std::string::npos) << e.reason();
  }
}

int RunSimloc(const std::string& args) {
  const int status = std::system((std::string(SIMLOC_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Through the binary: a rerun into a used folder is refused; --force gives a clean folder of the second run only.
TEST(OutputFolderTest, RerunsIntoAUsedFolderAreRefusedOrClean) {
  const test_support::ScopedTempDir tmp;
  const std::string scenario = std::string(SIMLOC_DATA_DIR) + "/tests/data/scenarios/short_drive.yaml";
  const std::filesystem::path out = tmp / "run";
  ASSERT_EQ(RunSimloc("run " + scenario + " --out " + out.string() + " --duration 0.5 --quiet"), 0);
  EXPECT_TRUE(std::filesystem::exists(out / "points.ply"));
  EXPECT_FALSE(IsIncompleteFolder(out));
  EXPECT_EQ(RunSimloc("run " + scenario + " --out " + out.string() + " --duration 0.5 --quiet"), 2);
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));  // the refused rerun touched nothing
  ASSERT_EQ(RunSimloc("run " + scenario + " --out " + out.string() +
                " --duration 0.5 --quiet --force --set outputs.points_ply=false --set outputs.scans=false"),
            0);
  EXPECT_FALSE(std::filesystem::exists(out / "points.ply"));  // not left over from the first run
  EXPECT_FALSE(std::filesystem::exists(out / "scans.bin"));
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));
  EXPECT_FALSE(IsIncompleteFolder(out));
}

// kill -9 in the middle of `simloc dataset`: the folder stays marked and the loader refuses it.
TEST(OutputFolderTest, AKilledDatasetLeavesAMarkedFolderTheLoaderRefuses) {
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path out = tmp / "ds";
  const std::string scenario = std::string(SIMLOC_DATA_DIR) + "/tests/data/scenarios/short_drive.yaml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
    execl(SIMLOC_BINARY, SIMLOC_BINARY, "dataset", scenario.c_str(), "--out", out.c_str(), "--rate", "20",
          "--duration", "600", "--width", "64", "--height", "48", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait (bounded) until it has written images, then kill it without warning.
  bool writing = false;
  for (int i = 0; i < 1200 && !writing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::error_code ec;
    writing = std::filesystem::exists(out / "camera" / "rgb", ec) && !std::filesystem::is_empty(out / "camera" / "rgb", ec);
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(writing) << "the dataset run never wrote an image";
  EXPECT_TRUE(IsIncompleteFolder(out));
  EXPECT_THROW(LoadDataset(out), InputError);
  EXPECT_EQ(RunSimloc("dataset " + scenario + " --out " + out.string() + " --duration 0.2 --width 64 --height 48"), 2);
}

}  // namespace
}  // namespace simloc::sim
