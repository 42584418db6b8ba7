// Layering check: every #include of the project against the allowed-dependency table of docs/architecture.md,
// which is the single source of truth (the rules are parsed from it, nothing is repeated here). Plain C++ so
// it needs nothing beyond the toolchain. Used by the `layering` ctest (layering_main.cc) and its self-test.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace simloc::layering {

// One row of the table: files under `source` (a folder, FOLDER/** for a folder and everything below it, or one
// file) may include the project folders or headers of `project` and the libraries of `libraries`.
struct Row {
  std::string source;
  std::vector<std::string> project;
  std::vector<std::string> libraries;
  int doc_line = 0;
};

struct Rules {
  std::vector<Row> rows;                                             // in table order, lowest layer first
  std::map<std::string, std::vector<std::string>> library_prefixes;  // name -> include prefixes
  std::map<std::string, std::string> library_of_cmake_target;        // e.g. Eigen3::Eigen -> Eigen
};

// Parses the two tables between <!-- layering:libraries --> ... <!-- /layering:libraries --> and
// <!-- layering:rules --> ... <!-- /layering:rules --> of `doc`. Returns the errors in `errors` (the table
// itself breaking the rules: an unknown library, a folder that includes one not listed above it, ...).
Rules ParseRules(const std::filesystem::path& doc, std::vector<std::string>& errors);

struct Violation {
  std::string file;  // relative to the tree's root
  int line = 0;
  std::string include;  // as written, with its <> or ""
  std::string rule;     // what it breaks
};

// Checks every .h/.cc under root/<dir> for each of `dirs` (tests/data excluded: fixtures are data).
std::vector<Violation> CheckTree(const std::filesystem::path& root, const std::vector<std::string>& dirs,
                                 const Rules& rules);

std::string Format(const Violation& v);

// Checks the table against the CMake links: every folder and library a row allows must be linked by the
// folder's target, directly or through a PUBLIC link, and every simloc_module target needs a row. Reads the
// simloc_module(...) and target_link_libraries(X INTERFACE ...) calls of root/<dir>/CMakeLists.txt for `dirs`.
// Returns one message per mismatch.
std::vector<std::string> CheckLinks(const std::filesystem::path& root, const std::vector<std::string>& dirs,
                                    const Rules& rules);

}  // namespace simloc::layering
