// libFuzzer target: scenario files (sim/scenario/scenario.h). The input is the text of a scenario file, loaded as
// if it were tests/data/scenarios/fuzz_input.yaml (so it reaches the tiny test world beside it and the shipped
// worlds and robots), then checked as far as `simloc validate` goes: the camera, the `localizer:` and `expect:`
// sections and the localizer spec, short of building a map. Each step must succeed or throw InputError
// (tests/fuzz/fuzz_support.h). Run: scripts/fuzz scenario_loader SECONDS.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/evaluation/evaluation_sections.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/camera_sensor.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kName = std::string(SIMLOC_DATA_DIR) + "/tests/data/scenarios/fuzz_input.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  simloc::fuzz::AcceptOrInputError([&] {
    const simloc::sim::Scenario s = simloc::sim::LoadScenarioFromString(text, kName);
    if (s.robot.camera.enabled) {
      const std::string source = s.robot.source.empty() ? std::string("robot") : s.robot.source;
      simloc::sim::CameraIntrinsicsFromParams(s.robot.camera, source);
      simloc::sim::CameraResponseFromParams(s.robot.camera).ValidateOrThrow(source);
    }
    if (const auto sections = simloc::sim::ParseEvaluationSections(s))
      simloc::sim::LocalizerSpecFromConfig(sections->localizer);
  });
  return 0;
}
