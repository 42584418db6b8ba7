// Expectations: the checks a run ends with, as plain results (name, ok, message), the exit code they imply and
// their JUnit XML report for CI runners. The runner adds "run completed"; the localizer evaluation
// (sim/evaluation/) appends one result per `expect:` entry of the scenario.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace simloc::sim {

struct ExpectationResult {
  std::string name;     // e.g. "run completed", "position_error_mean_m <= 0.3"
  bool ok = false;
  std::string message;  // what was measured, and by how much it missed
  double time_s = 0.0;  // wall time attributed to the check (JUnit `time`), optional
};

bool AllPassed(const std::vector<ExpectationResult>& results);
// 0 when every expectation held, 1 otherwise (the CLI's exit code convention).
int ExitCodeFor(const std::vector<ExpectationResult>& results);
// One line per result: "PASS name: message" / "FAIL name: message".
std::string FormatResults(const std::vector<ExpectationResult>& results);
// JUnit XML: one <testsuite name=suite_name> with one <testcase> per result (failures carry the message).
std::string JUnitXml(const std::string& suite_name, const std::vector<ExpectationResult>& results,
                     double total_time_s);
// Writes JUnitXml atomically (temporary + rename); creates missing parent folders.
void WriteJUnit(const std::filesystem::path& file, const std::string& suite_name,
                const std::vector<ExpectationResult>& results, double total_time_s);

}  // namespace simloc::sim
