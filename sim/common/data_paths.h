// Finding worlds, robots and scenarios: a value that names a file (contains '/' or ends in .yaml) is taken
// relative to the file that mentions it; a bare name like "campus" is looked up in <data>/worlds/campus.yaml.
// <data> is $SIMLOC_DATA_DIR when set, else the source tree the binary was built from.
#pragma once

#include <filesystem>
#include <string>

namespace simloc::sim {

std::filesystem::path DataDirectory();
// kind: "worlds", "robots" or "scenarios". `referencing_dir` is the folder of the file that names it.
std::filesystem::path ResolveDataFile(const std::string& value, const std::string& kind,
                                      const std::filesystem::path& referencing_dir);

}  // namespace simloc::sim
