// libFuzzer target: camera datasets (sim/recording/dataset_loader.h). A dataset is a folder, so the input is a
// packed folder: sections that each start with a line "=== NAME" and hold that file's bytes and one newline
// (scripts/fuzz packs tests/data/datasets/*/ this way for the seeds). Names are relative paths of plain
// components (at most 16 files); others are ignored, so no input writes outside the process's own scratch
// folder. The folder is loaded with LoadDataset and the first frames' images with LoadDatasetImage; each must
// succeed or throw InputError (tests/fuzz/fuzz_support.h). Run: scripts/fuzz dataset_loader SECONDS.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "sim/recording/dataset_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace fs = std::filesystem;

// A relative path of at most 4 plain components ([A-Za-z0-9_.-], no "." or ".."), so that an input can lay out
// any dataset folder but never write outside the scratch folder.
bool IsSafeName(std::string_view name) {
  if (name.empty() || name.size() > 80 || name.front() == '/') return false;
  int components = 0;
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find('/', start);
    if (end == std::string_view::npos) end = name.size();
    const std::string_view part = name.substr(start, end - start);
    if (part.empty() || part == "." || part == ".." || ++components > 4) return false;
    for (const char c : part) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '.' || c == '-';
      if (!ok) return false;
    }
    start = end + 1;
  }
  return true;
}

// The process's scratch folder, emptied and refilled for every input, removed when the fuzzer exits.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("simloc_fuzz_dataset_" + std::to_string(getpid()));
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const fs::path& ScratchDir() {
  static const Scratch scratch;
  return scratch.dir;
}

void Unpack(std::string_view input, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  int files = 0;
  constexpr std::string_view kMarker = "=== ";
  std::size_t at = input.substr(0, kMarker.size()) == kMarker ? 0 : input.find("\n=== ");
  if (at != 0 && at != std::string_view::npos) ++at;  // skip the newline before the marker
  while (at != std::string_view::npos) {
    const std::size_t name_end = input.find('\n', at);
    if (name_end == std::string_view::npos) break;
    const std::string_view name = input.substr(at + kMarker.size(), name_end - at - kMarker.size());
    std::size_t next = input.find("\n=== ", name_end);
    const std::size_t body_end = next == std::string_view::npos ? input.size() : next;  // the newline is the packer's
    const std::string_view body =
        body_end > name_end ? input.substr(name_end + 1, body_end - name_end - 1) : std::string_view();
    if (IsSafeName(name) && ++files <= 16) {
      const fs::path file = dir / std::string(name);
      std::error_code ec;
      fs::create_directories(file.parent_path(), ec);
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out.write(body.data(), static_cast<std::streamsize>(body.size()));
    }
    at = next == std::string_view::npos ? next : next + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  Unpack(input, ScratchDir());
  simloc::fuzz::AcceptOrInputError([&] {
    const simloc::sim::Dataset ds = simloc::sim::LoadDataset(ScratchDir());
    for (std::size_t i = 0; i < std::min<std::size_t>(ds.frames.size(), 3); ++i) simloc::sim::LoadDatasetImage(ds, i);
  });
  return 0;
}
