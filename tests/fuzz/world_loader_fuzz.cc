// libFuzzer target: world files (sim/world/world_loader.h). The input is the text of a world file, loaded as if it
// were worlds/fuzz_input.yaml, so `include:` and heightmap paths reach the shipped worlds and images. The load
// must succeed or throw InputError (tests/fuzz/fuzz_support.h). Run: scripts/fuzz world_loader SECONDS.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/world/world_loader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kName = std::string(SIMLOC_DATA_DIR) + "/worlds/fuzz_input.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  simloc::fuzz::AcceptOrInputError([&] { simloc::sim::LoadWorldFromString(text, kName); });
  return 0;
}
