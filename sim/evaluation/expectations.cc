// Expectation results: exit code, text report and JUnit XML.
#include "sim/evaluation/expectations.h"

#include <cstdio>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"

namespace simloc::sim {
namespace {

std::string XmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters even when escaped.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string Seconds(double s) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3f", s);
  return buf;
}

}  // namespace

bool AllPassed(const std::vector<ExpectationResult>& results) {
  for (const ExpectationResult& r : results) {
    if (!r.ok) return false;
  }
  return true;
}

int ExitCodeFor(const std::vector<ExpectationResult>& results) { return AllPassed(results) ? 0 : 1; }

std::string FormatResults(const std::vector<ExpectationResult>& results) {
  std::string out;
  for (const ExpectationResult& r : results) {
    out += (r.ok ? "PASS " : "FAIL ") + r.name;
    if (!r.message.empty()) out += ": " + r.message;
    out += "\n";
  }
  return out;
}

std::string JUnitXml(const std::string& suite_name, const std::vector<ExpectationResult>& results,
                     double total_time_s) {
  int failures = 0;
  for (const ExpectationResult& r : results) failures += r.ok ? 0 : 1;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites tests=\"" + std::to_string(results.size()) + "\" failures=\"" + std::to_string(failures) +
         "\" time=\"" + Seconds(total_time_s) + "\">\n";
  xml += "  <testsuite name=\"" + XmlEscape(suite_name) + "\" tests=\"" + std::to_string(results.size()) +
         "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\" time=\"" + Seconds(total_time_s) + "\">\n";
  for (const ExpectationResult& r : results) {
    xml += "    <testcase classname=\"" + XmlEscape(suite_name) + "\" name=\"" + XmlEscape(r.name) + "\" time=\"" +
           Seconds(r.time_s) + "\"";
    if (r.ok) {
      if (r.message.empty()) {
        xml += "/>\n";
      } else {
        xml += ">\n      <system-out>" + XmlEscape(r.message) + "</system-out>\n    </testcase>\n";
      }
    } else {
      xml += ">\n      <failure message=\"" + XmlEscape(r.message) + "\">" + XmlEscape(r.message) +
             "</failure>\n    </testcase>\n";
    }
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

void WriteJUnit(const std::filesystem::path& file, const std::string& suite_name,
                const std::vector<ExpectationResult>& results, double total_time_s) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw InputError(file.string(), 0, "", "cannot create folder: " + ec.message());
  WriteFileAtomically(file, JUnitXml(suite_name, results, total_time_s));
}

}  // namespace simloc::sim
