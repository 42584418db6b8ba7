// PLY point clouds and meshes (docs/formats.md, "Point clouds"): the one writer and the one reader of the
// simulator, so MeshLab, CloudCompare and PCL open every cloud it writes (scan points, tilt sweeps, the
// world mesh) and `simloc map --points` reads what they write. The writer emits binary little-endian PLY
// with float x y z, optional uchar red green blue, an optional uint label per vertex and optional triangle
// faces; files go through AtomicFile, so a final name only ever holds a complete file.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace simloc::sim {

struct PlyMesh {
  std::string comment;                             // one header comment line (no newline)
  std::vector<Eigen::Vector3f> vertices_m;         // x y z
  bool with_colors = false;                        // then colors has one sRGB colour per vertex
  std::vector<std::array<uint8_t, 3>> colors;      // red green blue
  std::string label_name;                          // non-empty: labels has one value per vertex ("property uint NAME")
  std::vector<uint32_t> labels;
  bool with_faces = false;                         // a face element (written even when it is empty)
  std::vector<std::array<uint32_t, 3>> faces;      // triangles as vertex indices
};

// The header of a binary little-endian PLY with `vertices` vertices and `faces` faces laid out as `layout`
// says (its vectors are not read).
std::string PlyHeader(const PlyMesh& layout, std::size_t vertices, std::size_t faces);

// Writes `mesh` atomically. Throws std::invalid_argument when its vectors disagree with its layout, and
// InputError(path, 0, key, ...) when the file cannot be written.
void WritePly(const std::filesystem::path& path, const PlyMesh& mesh, const std::string& key = "");

// A point cloud too large to hold, streamed vertex by vertex: the body goes to a temporary, and Commit() writes
// the header with the final count in front of it, atomically. Without Commit() nothing appears under `path`.
class PlyPointStream {
 public:
  // `label_name` non-empty: each point carries a uint of that name. Throws InputError when it cannot write.
  PlyPointStream(std::filesystem::path path, std::string comment, std::string label_name, std::string key = "");
  ~PlyPointStream();
  PlyPointStream(const PlyPointStream&) = delete;
  PlyPointStream& operator=(const PlyPointStream&) = delete;

  void Add(const Eigen::Vector3f& p_m, uint32_t label = 0);
  void Flush() { body_.flush(); }
  void Commit();
  int64_t count() const { return count_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path body_path_;
  PlyMesh layout_;
  std::string key_;
  std::ofstream body_;
  int64_t count_ = 0;
};

// Reads a PLY file: ascii or binary_little_endian, the vertex element first with x, y, z of any scalar type,
// red/green/blue when all three are present (with_colors), and a face element of triangles when present
// (with_faces); other properties and elements after those are skipped. Throws InputError(path, header line,
// "", reason) on anything it cannot read: a missing file, no PLY magic, big-endian data, a missing x/y/z, an
// unknown type, a non-triangle face, an index out of range or a file that ends early.
PlyMesh ReadPly(const std::filesystem::path& path);

// The vertex positions of ReadPly(path).
std::vector<Eigen::Vector3f> ReadPlyPoints(const std::filesystem::path& path);

}  // namespace simloc::sim
