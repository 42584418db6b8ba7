// OutputFolder: the --out folder of `simloc run` and `simloc dataset`, which never mixes two runs.
// Prepare() refuses a folder that already holds something (any entry but *.log files: a sweep puts its run log
// there first) unless `force`, which clears it; it then writes the marker file INCOMPLETE before anything else.
// MarkComplete() removes the marker as the very last write. So a run killed at any moment (kill -9 included)
// leaves a folder marked INCOMPLETE, and a finished one has no marker; loaders refuse a marked folder
// (RequireCompleteFolder). docs/formats.md, "Run folders".
#pragma once

#include <filesystem>
#include <string>

namespace simloc::sim {

inline constexpr const char* kIncompleteMarker = "INCOMPLETE";

class OutputFolder {
 public:
  // `command` goes into the marker (what was writing here). Throws InputError (key --out) for a used folder
  // without `force`, a path that is not a folder, or one that cannot be created.
  static OutputFolder Prepare(const std::filesystem::path& dir, bool force, const std::string& command);

  const std::filesystem::path& dir() const { return dir_; }
  // Removes the INCOMPLETE marker: call after the last file is written.
  void MarkComplete() const;

 private:
  explicit OutputFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}
  std::filesystem::path dir_;
};

// True when `dir` carries the INCOMPLETE marker (a run still writing, or killed).
bool IsIncompleteFolder(const std::filesystem::path& dir);
// Throws InputError naming `dir` when it is marked incomplete; `what` says what the caller wanted to read.
void RequireCompleteFolder(const std::filesystem::path& dir, const std::string& what);

}  // namespace simloc::sim
