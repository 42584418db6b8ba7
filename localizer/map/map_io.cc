// Map files: binary save/load with validation and the PNG preview (format in docs/formats.md, "Map files").
#include "localizer/map/map_io.h"

#include <zlib.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>
#include <vector>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"
#include "localizer/map/elevation_map.h"
#include "localizer/map/mls_map.h"

namespace simloc {
namespace {

static_assert(std::endian::native == std::endian::little, "map files are little-endian; add byte swapping");
static_assert(sizeof(MlsPatch) == 12, "MLS patches are stored as three packed floats");
static_assert(sizeof(MlsFaceBox) == 16, "MLS face boxes are stored as u32 cell, 4 x u8, 2 x f32");

constexpr char kMagic[6] = {'S', 'L', 'M', 'A', 'P', '\0'};
constexpr char kKindMls = 'M';
constexpr char kKindElevation = 'E';
constexpr std::size_t kCrcOffset = 92;

template <typename T>
void Put(std::vector<unsigned char>& buf, std::size_t offset, const T& value) {
  std::memcpy(buf.data() + offset, &value, sizeof(T));
}
template <typename T>
T Get(const std::vector<unsigned char>& buf, std::size_t offset) {
  T value;
  std::memcpy(&value, buf.data() + offset, sizeof(T));
  return value;
}

uint32_t Crc32(const unsigned char* header, std::size_t header_bytes, const unsigned char* payload,
               std::size_t payload_bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32_z(crc, header, header_bytes);
  crc = crc32_z(crc, payload, payload_bytes);
  return static_cast<uint32_t>(crc);
}

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& key, const std::string& reason) {
  throw InputError(path.string(), 0, key, reason);
}

}  // namespace

void SaveMap(const Map& map, const std::filesystem::path& path) {
  std::vector<unsigned char> header(kMapFileHeaderBytes, 0);
  std::memcpy(header.data(), kMagic, sizeof(kMagic));
  const MapGrid* grid = nullptr;
  const unsigned char* payload_a = nullptr;
  std::size_t bytes_a = 0;
  const unsigned char* payload_b = nullptr;
  std::size_t bytes_b = 0;
  const unsigned char* payload_c = nullptr;
  std::size_t bytes_c = 0;
  uint32_t num_face_boxes = 0;
  uint64_t num_patches = 0;
  float gap = 0, clearance = 0, max_ground_depth = 0;
  std::vector<uint32_t> mls_offsets;  // row-major copies of an MLS map's storage
  std::vector<MlsPatch> mls_patches;
  if (const auto* mls = dynamic_cast<const MlsMap*>(&map)) {
    header[6] = kKindMls;
    grid = &mls->grid();
    mls_offsets = mls->cell_offsets();
    mls_patches = mls->patches();
    payload_a = reinterpret_cast<const unsigned char*>(mls_offsets.data());
    bytes_a = mls_offsets.size() * sizeof(uint32_t);
    payload_b = reinterpret_cast<const unsigned char*>(mls_patches.data());
    bytes_b = mls_patches.size() * sizeof(MlsPatch);
    num_patches = mls_patches.size();
    gap = static_cast<float>(mls->params().gap_threshold_m);
    clearance = static_cast<float>(mls->params().clearance_m);
    max_ground_depth = static_cast<float>(mls->params().max_ground_depth_m);
    payload_c = reinterpret_cast<const unsigned char*>(mls->face_boxes().data());
    num_face_boxes = static_cast<uint32_t>(mls->face_boxes().size());
    bytes_c = mls->face_boxes().size() * sizeof(MlsFaceBox);
  } else if (const auto* elevation = dynamic_cast<const ElevationMap*>(&map)) {
    header[6] = kKindElevation;
    grid = &elevation->grid();
    payload_a = reinterpret_cast<const unsigned char*>(elevation->heights_m().data());
    bytes_a = elevation->heights_m().size() * sizeof(float);
  } else {
    Fail(path, "kind", "cannot save a map of kind '" + map.Kind() + "'");
  }
  Put<uint32_t>(header, 8, num_face_boxes > 0 ? kMapFileVersion : kMapFileVersionNoFaceBoxes);
  Put<uint32_t>(header, 12, static_cast<uint32_t>(kMapFileHeaderBytes));
  Put<double>(header, 16, grid->cell_m);
  Put<double>(header, 24, grid->origin_x_m);
  Put<double>(header, 32, grid->origin_y_m);
  Put<int32_t>(header, 40, grid->cols);
  Put<int32_t>(header, 44, grid->rows);
  Put<uint64_t>(header, 48, grid->NumCells());
  Put<uint64_t>(header, 56, num_patches);
  Put<float>(header, 64, gap);
  Put<float>(header, 68, clearance);
  Put<float>(header, 72, max_ground_depth);
  Put<uint32_t>(header, 76, num_face_boxes);
  Put<uint64_t>(header, 80, bytes_a + bytes_b + bytes_c);
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32_z(crc, header.data(), kCrcOffset);
  if (bytes_a) crc = crc32_z(crc, payload_a, bytes_a);
  if (bytes_b) crc = crc32_z(crc, payload_b, bytes_b);
  if (bytes_c) crc = crc32_z(crc, payload_c, bytes_c);
  Put<uint32_t>(header, kCrcOffset, static_cast<uint32_t>(crc));

  // A temporary unique to this writer, so two processes filling the same cache entry do not interleave.
  AtomicFile out(path);
  out.Write(header.data(), header.size());
  if (bytes_a) out.Write(payload_a, bytes_a);
  if (bytes_b) out.Write(payload_b, bytes_b);
  if (bytes_c) out.Write(payload_c, bytes_c);
  out.Commit();
}

LoadedMap LoadMapWithInfo(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) Fail(path, "", "no such map file");
  const uint64_t file_bytes = std::filesystem::file_size(path, ec);
  if (ec) Fail(path, "", "cannot read the file size: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "", "cannot open the map file");
  std::vector<unsigned char> data(file_bytes);
  if (file_bytes > 0 && !in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(file_bytes)))
    Fail(path, "", "read failed");
  return LoadMapFromBytes(data, path);
}

LoadedMap LoadMapFromBytes(const std::vector<unsigned char>& data, const std::filesystem::path& path) {
  const uint64_t file_bytes = data.size();
  if (file_bytes < 8 || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0)
    Fail(path, "magic", "not a simloc map file (the file does not start with \"SLMAP\\0\")");
  const char kind = static_cast<char>(data[6]);
  if ((kind != kKindMls && kind != kKindElevation) || data[7] != 0)
    Fail(path, "magic", std::string("unknown map kind byte '") +
                            (std::isprint(static_cast<unsigned char>(kind)) ? std::string(1, kind) : "?") +
                            "' (expected 'M' or 'E')");
  if (file_bytes < kMapFileHeaderBytes)
    Fail(path, "header", "truncated: " + std::to_string(file_bytes) + " bytes, the header alone has " +
                             std::to_string(kMapFileHeaderBytes));
  MapFileInfo info;
  info.kind = kind == kKindMls ? "mls" : "elevation";
  info.file_bytes = file_bytes;
  info.version = Get<uint32_t>(data, 8);
  if (info.version != kMapFileVersion && info.version != kMapFileVersionNoFaceBoxes)
    Fail(path, "version", "unsupported map file version " + std::to_string(info.version) + " (this build reads " +
                              std::to_string(kMapFileVersionNoFaceBoxes) + " and " + std::to_string(kMapFileVersion) +
                              ")");
  if (Get<uint32_t>(data, 12) != kMapFileHeaderBytes) Fail(path, "header", "unexpected header size");
  info.cell_m = Get<double>(data, 16);
  info.origin_x_m = Get<double>(data, 24);
  info.origin_y_m = Get<double>(data, 32);
  info.cols = Get<int32_t>(data, 40);
  info.rows = Get<int32_t>(data, 44);
  info.num_cells = Get<uint64_t>(data, 48);
  info.num_patches = Get<uint64_t>(data, 56);
  info.payload_bytes = Get<uint64_t>(data, 80);
  info.crc32 = Get<uint32_t>(data, kCrcOffset);
  const uint32_t num_face_boxes = Get<uint32_t>(data, 76);
  info.num_face_boxes = num_face_boxes;
  if (Get<uint32_t>(data, 88) != 0 || (info.version == kMapFileVersionNoFaceBoxes && num_face_boxes != 0))
    Fail(path, "reserved", "reserved header bytes 76..79 (version 1) or 88..91 are not 0 (a newer or damaged file)");
  if (kind == kKindElevation && num_face_boxes != 0)
    Fail(path, "num_face_boxes", "elevation maps hold no MLS face boxes");
  if (info.cols <= 0 || info.rows <= 0 || static_cast<uint64_t>(info.cols) * info.rows > (1ull << 31))
    Fail(path, "dims", "bad grid size " + std::to_string(info.cols) + " x " + std::to_string(info.rows));
  if (const auto error = GridRangeError(
          MapGrid{info.cell_m, info.origin_x_m, info.origin_y_m, info.cols, info.rows}))
    Fail(path, error->first, error->second);
  const float params_m[3] = {Get<float>(data, 64), Get<float>(data, 68), Get<float>(data, 72)};
  for (int k = 0; k < 3; ++k) {
    const char* names[3] = {"gap_threshold_m", "clearance_m", "max_ground_depth_m"};
    if (kind == kKindElevation && params_m[k] != 0.0f)
      Fail(path, names[k], "an elevation map's MLS parameter bytes must be 0");
    if (!(params_m[k] >= 0.0f && params_m[k] <= 1000.0f))
      Fail(path, names[k], "MLS parameter " + std::to_string(params_m[k]) + " m is not in [0, 1000] m");
  }
  if (info.num_cells != static_cast<uint64_t>(info.cols) * info.rows)
    Fail(path, "num_cells", "cell count disagrees with the grid size");
  if (kind == kKindElevation && info.num_patches != 0) Fail(path, "num_patches", "elevation maps hold no patches");
  if (info.num_patches >= (1ull << 32)) Fail(path, "num_patches", "too many patches");
  const uint64_t expected_payload = kind == kKindMls ? (info.num_cells + 1) * sizeof(uint32_t) + info.num_patches * sizeof(MlsPatch) +
                                                           uint64_t(num_face_boxes) * sizeof(MlsFaceBox)
                                                     : info.num_cells * sizeof(float);
  if (info.payload_bytes != expected_payload)
    Fail(path, "payload_bytes", "payload size " + std::to_string(info.payload_bytes) + " disagrees with the header (" +
                                    std::to_string(expected_payload) + ")");
  if (file_bytes < kMapFileHeaderBytes + expected_payload)
    Fail(path, "payload", "truncated: " + std::to_string(file_bytes) + " bytes, expected " +
                              std::to_string(kMapFileHeaderBytes + expected_payload));
  if (file_bytes > kMapFileHeaderBytes + expected_payload)
    Fail(path, "payload", std::to_string(file_bytes - kMapFileHeaderBytes - expected_payload) +
                              " unexpected trailing bytes after the payload");
  const unsigned char* payload = data.data() + kMapFileHeaderBytes;
  const uint32_t crc = Crc32(data.data(), kCrcOffset, payload, expected_payload);
  if (crc != info.crc32) Fail(path, "crc32", "checksum mismatch: the file is corrupted");

  MapGrid grid{info.cell_m, info.origin_x_m, info.origin_y_m, info.cols, info.rows};
  LoadedMap loaded;
  try {
    if (kind == kKindMls) {
      std::vector<uint32_t> offsets(info.num_cells + 1);
      std::memcpy(offsets.data(), payload, offsets.size() * sizeof(uint32_t));
      std::vector<MlsPatch> patches(info.num_patches);
      if (!patches.empty())
        std::memcpy(patches.data(), payload + offsets.size() * sizeof(uint32_t), patches.size() * sizeof(MlsPatch));
      std::vector<MlsFaceBox> face_boxes(num_face_boxes);
      if (!face_boxes.empty())
        std::memcpy(face_boxes.data(),
                    payload + offsets.size() * sizeof(uint32_t) + patches.size() * sizeof(MlsPatch),
                    face_boxes.size() * sizeof(MlsFaceBox));
      MlsMapParams params;
      params.gap_threshold_m = Get<float>(data, 64);
      params.clearance_m = Get<float>(data, 68);
      params.max_ground_depth_m = Get<float>(data, 72);
      loaded.map = std::make_unique<MlsMap>(grid, params, std::move(offsets), std::move(patches),
                                            std::move(face_boxes));
    } else {
      std::vector<float> heights(info.num_cells);
      std::memcpy(heights.data(), payload, heights.size() * sizeof(float));
      loaded.map = std::make_unique<ElevationMap>(grid, std::move(heights));
    }
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    Fail(path, e.key(), e.reason());
  }
  loaded.info = info;
  return loaded;
}

std::unique_ptr<Map> LoadMap(const std::filesystem::path& path) { return LoadMapWithInfo(path).map; }

std::size_t MapMemoryBytes(const Map& map) {
  if (const auto* mls = dynamic_cast<const MlsMap*>(&map)) return mls->MemoryBytes();
  if (const auto* elevation = dynamic_cast<const ElevationMap*>(&map)) return elevation->MemoryBytes();
  return 0;
}

void WriteMapPreviewPng(const Map& map, const std::filesystem::path& path, int max_side_px) {
  const MapGrid* grid = nullptr;
  const auto* mls = dynamic_cast<const MlsMap*>(&map);
  const auto* elevation = dynamic_cast<const ElevationMap*>(&map);
  if (mls) grid = &mls->grid();
  else if (elevation) grid = &elevation->grid();
  else Fail(path, "kind", "cannot preview a map of kind '" + map.Kind() + "'");

  // Top height per cell (row 0 of the image = northmost row), NaN when unknown.
  cv::Mat top(grid->rows, grid->cols, CV_32F);
  cv::Mat multi(grid->rows, grid->cols, CV_8U, cv::Scalar(0));
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int j = 0; j < grid->rows; ++j) {
    for (int i = 0; i < grid->cols; ++i) {
      float h = std::numeric_limits<float>::quiet_NaN();
      if (mls) {
        const auto patches = mls->Patches(i, j);
        if (!patches.empty()) h = patches.back().z_m;
        if (patches.size() > 1) multi.at<uint8_t>(grid->rows - 1 - j, i) = 1;
      } else {
        h = elevation->HeightAt(i, j);
      }
      top.at<float>(grid->rows - 1 - j, i) = h;
      if (!std::isnan(h)) {
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    }
  }
  cv::Mat grey(grid->rows, grid->cols, CV_8U);
  const float span = hi > lo ? hi - lo : 1.0f;
  for (int r = 0; r < grey.rows; ++r)
    for (int c = 0; c < grey.cols; ++c) {
      const float h = top.at<float>(r, c);
      grey.at<uint8_t>(r, c) = std::isnan(h) ? 0 : static_cast<uint8_t>(std::lround(255.0f * (h - lo) / span));
    }
  cv::Mat color;
  cv::applyColorMap(grey, color, cv::COLORMAP_TURBO);
  for (int r = 0; r < grey.rows; ++r)
    for (int c = 0; c < grey.cols; ++c) {
      if (std::isnan(top.at<float>(r, c))) color.at<cv::Vec3b>(r, c) = cv::Vec3b(40, 40, 40);
      else if (multi.at<uint8_t>(r, c)) color.at<cv::Vec3b>(r, c) = cv::Vec3b(255, 0, 255);
    }
  const int side = std::max(color.cols, color.rows);
  if (max_side_px > 0 && side > max_side_px) {
    const double scale = double(max_side_px) / side;
    cv::resize(color, color, cv::Size(), scale, scale, cv::INTER_NEAREST);
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), color);
  } catch (const cv::Exception& e) {
    Fail(path, "", std::string("cannot write the PNG: ") + e.what());
  }
  if (!ok) Fail(path, "", "cannot write the PNG");
}

}  // namespace simloc
