// What every libFuzzer target of tests/fuzz checks: the code under test may accept its input or reject it with
// InputError (the project's one error type for bad input); any other exception is a finding, reported on stderr
// and turned into an abort so that libFuzzer stores the input. Crashes, hangs (-timeout), leaks and undefined
// behaviour are found by libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer themselves.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "localizer/common/input_error.h"

namespace simloc::fuzz {

// Runs `load`; returns true when it succeeded, false when it threw InputError. Aborts on anything else.
template <typename Load>
bool AcceptOrInputError(Load&& load) {
  try {
    load();
    return true;
  } catch (const InputError& e) {
    // Bounded messages (issue 14): a hostile value must not turn into a huge error line.
    if (std::string(e.what()).size() > 4000) {
      std::fprintf(stderr, "fuzz finding: an InputError message of %zu characters\n", std::string(e.what()).size());
      std::abort();
    }
    return false;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: %s thrown (not InputError): %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding: a non-std exception thrown\n");
    std::abort();
  }
}

}  // namespace simloc::fuzz
