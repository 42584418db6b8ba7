// AtomicFile: the one way this project writes a file so that its final name only ever holds a complete file.
// The bytes go to a temporary beside the final path, under a name unique to this process and call (two
// writers of the same file, in one process or in two, never share a temporary), and Commit() renames it over
// the final path. A writer that throws, or is destroyed, before Commit() removes its temporary, and a file
// that already exists under the final name stays as it was. rename() within one folder is atomic on POSIX.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace simloc {

// A fresh temporary name beside `path`: "NAME.tmp.PID.N", or with keep_extension "STEM.tmp.PID.N.EXT" for
// writers that pick the encoding from the extension (OpenCV's imwrite and FileStorage).
std::filesystem::path UniqueTempPath(const std::filesystem::path& path, bool keep_extension = false);

// Renames the finished temporary `tmp` to `path`. Throws InputError(path, 0, key, ...) when it cannot, and then
// removes `tmp`.
void CommitTempFile(const std::filesystem::path& tmp, const std::filesystem::path& path, const std::string& key = "");

class AtomicFile {
 public:
  // Opens the temporary for binary writing. Throws InputError(path, 0, key, ...) when it cannot (the folder
  // must exist). `key` names the option or setting the path came from (e.g. "--out"), if any.
  explicit AtomicFile(std::filesystem::path path, std::string key = "");
  ~AtomicFile();  // without Commit(): closes and removes the temporary; the final path is untouched
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& out() { return out_; }
  void Write(const void* data, std::size_t bytes);
  // The object representation of `value` (the host is little-endian, as the binary formats are).
  template <typename T>
  void Put(const T& value) {
    Write(&value, sizeof(T));
  }
  // Flushes, checks that every write succeeded and renames the temporary to the final path. Throws InputError
  // when a write failed (disk full?) or the rename does; the temporary is removed either way.
  void Commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return tmp_; }
  bool committed() const { return committed_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::string key_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `bytes` to `path` through an AtomicFile.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes, const std::string& key = "");

}  // namespace simloc
