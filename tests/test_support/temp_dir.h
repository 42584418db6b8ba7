// TempDir: a fresh folder per test and process, removed at the end, so tests never share files under
// `ctest -j` or between two checkouts (no fixed /tmp names).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace simloc::test_support {

class TempDir {
 public:
  // TMP/simloc_<prefix>_<test name>_<pid>, created empty.
  explicit TempDir(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() /
              ("simloc_" + prefix + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
               std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace simloc::test_support
