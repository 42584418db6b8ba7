#include "localizer/common/input_error.h"

namespace simloc {
namespace {

// An error line echoes what the user wrote; a 1 MB value must not become a 1 MB line. Long texts keep their
// start and end around an ellipsis, so the line still reads and the value can still be found in the file.
std::string Bounded(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  const std::size_t tail = max_chars / 4;
  std::size_t head = max_chars - tail;
  // Don't cut a UTF-8 sequence in two: back off to a lead byte.
  while (head > 0 && (static_cast<unsigned char>(text[head]) & 0xC0) == 0x80) --head;
  std::size_t tail_start = text.size() - tail;
  while (tail_start < text.size() && (static_cast<unsigned char>(text[tail_start]) & 0xC0) == 0x80) ++tail_start;
  return text.substr(0, head) + "\u2026 (" + std::to_string(text.size()) + " chars) \u2026" + text.substr(tail_start);
}

std::string Format(const std::string& file, int line, const std::string& key, const std::string& reason) {
  std::string out = file.empty() ? std::string("<input>") : Bounded(file, 400);
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) {
    out += "key '";
    out += Bounded(key, 200);
    out += "': ";
  }
  out += Bounded(reason, 600);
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
