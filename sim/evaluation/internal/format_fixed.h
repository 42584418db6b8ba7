// Fixed-point text of a number, for the evaluation's messages and plot data.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

namespace simloc::sim::internal {

// `v` with `digits` digits after the point ("0.3000" for 0.3, 4).
inline std::string Fixed(double v, int digits) {
  std::ostringstream ss;
  ss << std::fixed << std::setprecision(digits) << v;
  return ss.str();
}

}  // namespace simloc::sim::internal
