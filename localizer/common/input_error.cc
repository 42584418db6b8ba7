#include "localizer/common/input_error.h"

namespace simloc {
namespace {

std::string Format(const std::string& file, int line, const std::string& key, const std::string& reason) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) {
    out += "key '";
    out += key;
    out += "': ";
  }
  out += reason;
  return out;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string reason)
    : std::runtime_error(Format(file, line, key, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace simloc
