#include "sim/recording/output_folder.h"

#include <fstream>
#include <system_error>

#include "localizer/common/input_error.h"

namespace simloc::sim {
namespace {

// A sweep opens the run's log in the folder before `simloc run` starts: logs are not a run's outputs.
bool IsLog(const std::filesystem::path& p) { return p.extension() == ".log"; }

}  // namespace

OutputFolder OutputFolder::Prepare(const std::filesystem::path& dir, bool force, const std::string& command) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir.string(), 0, "--out", "exists and is not a folder");
    std::string first;
    int entries = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (IsLog(entry.path())) continue;
      if (first.empty()) first = entry.path().filename().string();
      ++entries;
    }
    if (ec) throw InputError(dir.string(), 0, "--out", "cannot list the folder: " + ec.message());
    if (entries > 0) {
      if (!force) {
        const bool incomplete = std::filesystem::exists(dir / kIncompleteMarker, ec);
        throw InputError(dir.string(), 0, "--out",
                         std::string(incomplete ? "holds an incomplete earlier run" : "is not empty") + " (" +
                             std::to_string(entries) + " entries, e.g. '" + first.substr(0, 80) +
                             "'); writing into it would mix two runs: use a new folder, or --force to clear it first");
      }
      for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        if (IsLog(entry.path())) continue;
        std::filesystem::remove_all(entry.path(), ec);
        if (ec) throw InputError(dir.string(), 0, "--out", "cannot clear '" + entry.path().string() + "': " + ec.message());
      }
    }
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), 0, "--out", "cannot create output folder: " + ec.message());
  {
    std::ofstream marker(dir / kIncompleteMarker);
    marker << "This folder is being written by '" << command
           << "', or its writer was stopped before the end.\nIts files are not a complete run; loaders refuse it.\n";
    marker.flush();
    if (!marker) throw InputError(dir.string(), 0, "--out", "cannot write into the output folder");
  }
  return OutputFolder(dir);
}

void OutputFolder::MarkComplete() const {
  std::error_code ec;
  std::filesystem::remove(dir_ / kIncompleteMarker, ec);
}

bool IsIncompleteFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::exists(dir / kIncompleteMarker, ec);
}

void RequireCompleteFolder(const std::filesystem::path& dir, const std::string& what) {
  if (IsIncompleteFolder(dir)) {
    throw InputError((dir / kIncompleteMarker).string(), 0, "",
                     "the folder is marked incomplete (its run was still writing or was stopped): not a complete " +
                         what);
  }
}

}  // namespace simloc::sim
