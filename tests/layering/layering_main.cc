// layering_check ROOT: checks every #include under ROOT's localizer/, render/, sim/ and tests/ against the
// allowed-dependency table of ROOT/docs/architecture.md. Exit 0: clean; 1: includes that break it (one line
// each: file:line, the include, the rule) or table rows that the CMake links do not back; 2: the table itself
// is malformed or breaks the layer order.
#include <iostream>

#include "tests/layering/layering.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: layering_check ROOT\n";
    return 2;
  }
  const std::filesystem::path root = argv[1];
  std::vector<std::string> errors;
  const simloc::layering::Rules rules = simloc::layering::ParseRules(root / "docs" / "architecture.md", errors);
  for (const std::string& e : errors) std::cerr << e << "\n";
  if (!errors.empty()) return 2;
  const auto violations = simloc::layering::CheckTree(root, {"localizer", "render", "sim", "tests"}, rules);
  for (const auto& v : violations) std::cout << simloc::layering::Format(v) << "\n";
  const auto link_errors = simloc::layering::CheckLinks(root, {"localizer", "render", "sim"}, rules);
  for (const std::string& e : link_errors) std::cout << e << "\n";
  if (!link_errors.empty()) return 1;
  std::cout << violations.size() << " include(s) break the allowed-dependency table of docs/architecture.md ("
            << rules.rows.size() << " rows)\n";
  return violations.empty() ? 0 : 1;
}
