// InputError: the one exception type for bad user input (files, options, values).
// It carries the file, the 1-based line (0 when unknown), the key and a readable reason, so that the CLI
// can print "FILE:LINE: key 'KEY': REASON" and exit with code 2. Programmer errors use assertions instead.
#pragma once

#include <stdexcept>
#include <string>

namespace simloc {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, std::string reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

}  // namespace simloc
