// ScopedTempDir: a fresh directory for one test under the system temp directory, removed when it goes out of
// scope. Fixed names (/tmp/simloc_x) collide when ctest -j runs tests in parallel or two checkouts test at once;
// this name holds the test's own name, the process id and a random suffix, and creation fails over to a new
// suffix if the directory exists.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>

namespace simloc::test_support {

class ScopedTempDir {
 public:
  ScopedTempDir() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "simloc_test";
    for (char& c : name) {
      if (c == '/') c = '_';  // parameterised test names
    }
    std::random_device random;
    for (int attempt = 0; attempt < 100; ++attempt) {
      const std::filesystem::path candidate =
          std::filesystem::temp_directory_path() /
          ("simloc_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(random()));
      if (std::filesystem::create_directory(candidate)) {
        path_ = candidate;
        return;
      }
    }
    throw std::runtime_error("ScopedTempDir: no fresh directory after 100 attempts");
  }
  ~ScopedTempDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover directory is harmless
    std::filesystem::remove_all(path_, ignored);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// One fresh directory for the whole test process, removed at exit: for suite-level fixtures
// (SetUpTestSuite) whose files outlive one test object. ctest runs each discovered test in its own process.
inline const std::filesystem::path& ProcessTempDir() {
  static const ScopedTempDir dir;
  return dir.path();
}

}  // namespace simloc::test_support
