#include "sim/common/data_paths.h"

#include <cstdlib>

#ifndef SIMLOC_DATA_DIR
#define SIMLOC_DATA_DIR "."
#endif

namespace simloc::sim {

std::filesystem::path DataDirectory() {
  if (const char* env = std::getenv("SIMLOC_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return SIMLOC_DATA_DIR;
}

std::filesystem::path ResolveDataFile(const std::string& value, const std::string& kind,
                                      const std::filesystem::path& referencing_dir) {
  const bool is_path = value.find('/') != std::string::npos ||
                       (value.size() > 5 && value.substr(value.size() - 5) == ".yaml");
  if (is_path) {
    const std::filesystem::path p(value);
    return p.is_absolute() ? p : referencing_dir / p;
  }
  return DataDirectory() / kind / (value + ".yaml");
}

}  // namespace simloc::sim
