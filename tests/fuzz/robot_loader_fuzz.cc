// libFuzzer target: robot files (sim/robot/robot_loader.h). The input is the text of a robot file; it is loaded
// and validated, and each step must succeed or throw InputError (tests/fuzz/fuzz_support.h). The camera checks
// that `simloc validate` adds (sim/sensors) are reached by the scenario target through its `sensors:` section.
// Run: scripts/fuzz robot_loader SECONDS.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/robot/robot_loader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kName = std::string(SIMLOC_DATA_DIR) + "/robots/fuzz_input.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  simloc::fuzz::AcceptOrInputError([&] {
    const simloc::sim::RobotDescription robot = simloc::sim::LoadRobotFromString(text, kName);
    simloc::sim::ValidateRobot(robot);
  });
  return 0;
}
