// Map files: one binary format for MLS and elevation maps (magic, version, header, payload, CRC-32; laid out
// byte by byte in docs/formats.md, "Map files"), loaded with a single read, plus a PNG preview. Every defect of a
// file (missing, truncated, corrupted, wrong magic or version, bad header values) throws InputError naming the
// file and the defect.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "localizer/map/map.h"

namespace simloc {

// 2 (issue 15, MLS builder v5): bytes 76..79 count the MLS face boxes that follow the patches. Files without face
// boxes are still written as version 1, and both versions load.
inline constexpr uint32_t kMapFileVersion = 2;
inline constexpr uint32_t kMapFileVersionNoFaceBoxes = 1;
inline constexpr std::size_t kMapFileHeaderBytes = 96;

// What the header of a loaded file said.
struct MapFileInfo {
  std::string kind;  // "mls" or "elevation"
  uint32_t version = 0;
  double cell_m = 0;
  double origin_x_m = 0, origin_y_m = 0;
  int cols = 0, rows = 0;
  uint64_t num_cells = 0;
  uint64_t num_patches = 0;  // MLS only
  uint32_t num_face_boxes = 0;  // MLS only (version 2)
  uint64_t payload_bytes = 0;
  uint64_t file_bytes = 0;
  uint32_t crc32 = 0;  // verified when the load succeeded
};

struct LoadedMap {
  std::unique_ptr<Map> map;
  MapFileInfo info;
};

// Writes an MlsMap or ElevationMap (other Map types throw InputError), via a temporary file renamed into place,
// so a reader never sees half a file.
void SaveMap(const Map& map, const std::filesystem::path& path);
std::unique_ptr<Map> LoadMap(const std::filesystem::path& path);
LoadedMap LoadMapWithInfo(const std::filesystem::path& path);
// Same checks on the bytes of a whole file already in memory; `path` only names the file in errors (fuzzing and
// mutation tests use this seam).
LoadedMap LoadMapFromBytes(const std::vector<unsigned char>& data, const std::filesystem::path& path);

// Height-coloured top view (north up, one pixel per cell, scaled down to at most max_side_px): the highest
// surface of each cell in a turbo colour scale, unknown cells dark grey, MLS cells with several levels magenta.
void WriteMapPreviewPng(const Map& map, const std::filesystem::path& path, int max_side_px = 4096);

// Bytes a map holds in memory (cells, patches, pyramid).
std::size_t MapMemoryBytes(const Map& map);

}  // namespace simloc
