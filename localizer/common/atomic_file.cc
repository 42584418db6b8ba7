#include "localizer/common/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <system_error>

#include "localizer/common/input_error.h"

namespace simloc {

std::filesystem::path UniqueTempPath(const std::filesystem::path& path, bool keep_extension) {
  // The pid keeps processes apart, the counter keeps the writers of one process apart.
  static std::atomic<uint64_t> counter{0};
  const std::string tag = ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  std::filesystem::path tmp = path;
  if (keep_extension) {
    tmp.replace_filename(path.stem().string() + tag + path.extension().string());
  } else {
    tmp.replace_filename(path.filename().string() + tag);
  }
  return tmp;
}

void CommitTempFile(const std::filesystem::path& tmp, const std::filesystem::path& path, const std::string& key) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(path.string(), 0, key, "cannot rename the temporary file into place: " + ec.message());
  }
}

AtomicFile::AtomicFile(std::filesystem::path path, std::string key)
    : path_(std::move(path)), tmp_(UniqueTempPath(path_)), key_(std::move(key)) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_.string(), 0, key_, "cannot open the file for writing");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::Write(const void* data, std::size_t bytes) {
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

void AtomicFile::Commit() {
  if (committed_) throw std::logic_error("AtomicFile::Commit called twice for " + path_.string());
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    committed_ = true;  // nothing left to clean up
    throw InputError(path_.string(), 0, key_, "writing the file failed (disk full?)");
  }
  committed_ = true;
  CommitTempFile(tmp_, path_, key_);
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes, const std::string& key) {
  AtomicFile file(path, key);
  file.Write(bytes.data(), bytes.size());
  file.Commit();
}

}  // namespace simloc
