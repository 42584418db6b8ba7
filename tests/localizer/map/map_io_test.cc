// Map files: both kinds round-trip exactly, and every class of bad file (missing, truncated, corrupted,
// wrong magic, wrong version, bad cell size, trailing bytes, reserved bytes, and values outside the documented
// ranges under a valid checksum) throws InputError naming the file and the defect.
#include "localizer/map/map_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <unistd.h>
#include <zlib.h>

#include "localizer/map/elevation_map.h"
#include "localizer/common/input_error.h"
#include "localizer/map/mls_map.h"
#include "tests/test_support/temp_dir.h"

namespace simloc {
namespace {

namespace fs = std::filesystem;

fs::path TempPath(const std::string& name) { return test_support::ProcessTempDir() / name; }

MlsMap SmallMls() {
  MapGrid grid{0.2, -3.0, 4.0, 7, 5};
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    cells[c].push_back({0.01f * c, 0.1f, 0.002f});
    if (c % 3 == 0) cells[c].push_back({4.0f + 0.01f * c, 0.5f, 0.01f});
  }
  cells[11].clear();
  MlsMapParams params;
  params.clearance_m = 0.7;
  params.gap_threshold_m = 0.25;
  return MlsMap::FromCells(grid, params, cells);
}

ElevationMap SmallElevation() {
  MapGrid grid{0.25, 1.0, -2.0, 6, 4};
  std::vector<float> h(grid.NumCells());
  for (std::size_t c = 0; c < h.size(); ++c) h[c] = 0.1f * c;
  h[5] = std::numeric_limits<float>::quiet_NaN();
  return ElevationMap(grid, h);
}

std::vector<char> ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void WriteBytes(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects LoadMap to throw an InputError naming the file whose message contains `what`.
void ExpectBadFile(const fs::path& path, const std::string& what) {
  try {
    LoadMap(path);
    ADD_FAILURE() << "no error for " << path << " (expected '" << what << "')";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(MapIoTest, MlsRoundTripsExactly) {
  const MlsMap map = SmallMls();
  const fs::path path = TempPath("round.slmap");
  SaveMap(map, path);
  const LoadedMap loaded = LoadMapWithInfo(path);
  ASSERT_EQ(loaded.map->Kind(), "mls");
  const auto& back = dynamic_cast<const MlsMap&>(*loaded.map);
  EXPECT_EQ(back.grid().cell_m, map.grid().cell_m);
  EXPECT_EQ(back.grid().origin_x_m, map.grid().origin_x_m);
  EXPECT_EQ(back.grid().cols, map.grid().cols);
  EXPECT_EQ(back.grid().rows, map.grid().rows);
  EXPECT_EQ(back.cell_offsets(), map.cell_offsets());
  const std::vector<MlsPatch> back_patches = back.patches(), patches = map.patches();
  ASSERT_EQ(back_patches.size(), patches.size());
  EXPECT_EQ(std::memcmp(back_patches.data(), patches.data(), patches.size() * sizeof(MlsPatch)), 0);
  EXPECT_FLOAT_EQ(back.params().clearance_m, 0.7);
  EXPECT_FLOAT_EQ(back.params().gap_threshold_m, 0.25);
  EXPECT_EQ(loaded.info.num_patches, map.patches().size());
  EXPECT_EQ(loaded.info.file_bytes, fs::file_size(path));
  EXPECT_EQ(back.GroundHeights(-2.9, 4.1), map.GroundHeights(-2.9, 4.1));
  EXPECT_EQ(back.Cast({-2.5, 4.5, 2.0}, {0, 0, 1}, 10.0), map.Cast({-2.5, 4.5, 2.0}, {0, 0, 1}, 10.0));
}

TEST(MapIoTest, ElevationRoundTripsExactlyIncludingUnknownCells) {
  const ElevationMap map = SmallElevation();
  const fs::path path = TempPath("round_elev.slmap");
  SaveMap(map, path);
  const auto loaded = LoadMap(path);
  ASSERT_EQ(loaded->Kind(), "elevation");
  const auto& back = dynamic_cast<const ElevationMap&>(*loaded);
  ASSERT_EQ(back.heights_m().size(), map.heights_m().size());
  EXPECT_EQ(std::memcmp(back.heights_m().data(), map.heights_m().data(), map.heights_m().size() * sizeof(float)), 0);
  EXPECT_TRUE(std::isnan(back.heights_m()[5]));
  // Saving the loaded map again gives the same bytes.
  const fs::path again = TempPath("round_elev2.slmap");
  SaveMap(back, again);
  EXPECT_EQ(ReadBytes(path), ReadBytes(again));
}

TEST(MapIoTest, TruncatedFilesAreRejected) {
  const fs::path good = TempPath("good.slmap");
  SaveMap(SmallMls(), good);
  const std::vector<char> bytes = ReadBytes(good);
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{50}, kMapFileHeaderBytes, bytes.size() - 1}) {
    const fs::path bad = TempPath("truncated_" + std::to_string(keep) + ".slmap");
    WriteBytes(bad, std::vector<char>(bytes.begin(), bytes.begin() + keep));
    ExpectBadFile(bad, keep < 8 ? "not a simloc map" : "truncated");
  }
}

TEST(MapIoTest, CorruptedPayloadFailsTheChecksum) {
  const fs::path good = TempPath("good2.slmap");
  SaveMap(SmallElevation(), good);
  std::vector<char> bytes = ReadBytes(good);
  bytes[kMapFileHeaderBytes + 17] ^= 0x40;
  const fs::path bad = TempPath("corrupt.slmap");
  WriteBytes(bad, bytes);
  ExpectBadFile(bad, "checksum");
  // A corrupted origin in the header is covered by the checksum as well.
  bytes = ReadBytes(good);
  bytes[25] ^= 0x01;
  WriteBytes(bad, bytes);
  ExpectBadFile(bad, "checksum");
}

TEST(MapIoTest, WrongMagicKindVersionAndCellAreRejected) {
  const fs::path good = TempPath("good3.slmap");
  SaveMap(SmallMls(), good);
  const std::vector<char> bytes = ReadBytes(good);
  const fs::path bad = TempPath("bad_header.slmap");

  std::vector<char> b = bytes;
  b[0] = 'X';
  WriteBytes(bad, b);
  ExpectBadFile(bad, "not a simloc map");

  b = bytes;
  b[6] = 'Q';
  WriteBytes(bad, b);
  ExpectBadFile(bad, "kind");

  b = bytes;
  const uint32_t version = 7;
  std::memcpy(b.data() + 8, &version, sizeof(version));
  WriteBytes(bad, b);
  ExpectBadFile(bad, "version 7");

  for (double cell : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    b = bytes;
    std::memcpy(b.data() + 16, &cell, sizeof(cell));
    WriteBytes(bad, b);
    ExpectBadFile(bad, "must be > 0");
  }

  b = bytes;
  const int32_t cols = 0;
  std::memcpy(b.data() + 40, &cols, sizeof(cols));
  WriteBytes(bad, b);
  ExpectBadFile(bad, "grid size");

  b = bytes;
  b.push_back(0);
  WriteBytes(bad, b);
  ExpectBadFile(bad, "trailing");

  ExpectBadFile(TempPath("does_not_exist.slmap"), "no such map file");
}

// Rewrites the CRC (bytes 92..95) so a tampered value is caught by the value checks, not the checksum.
void FixCrc(std::vector<char>& b) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32_z(crc, reinterpret_cast<const Bytef*>(b.data()), 92);
  crc = crc32_z(crc, reinterpret_cast<const Bytef*>(b.data()) + kMapFileHeaderBytes, b.size() - kMapFileHeaderBytes);
  const uint32_t crc32_value = static_cast<uint32_t>(crc);
  std::memcpy(b.data() + 92, &crc32_value, sizeof(crc32_value));
}

TEST(MapIoTest, ValuesOutsideTheDocumentedRangesAreRejectedDespiteAValidChecksum) {
  const fs::path good_mls = TempPath("good_ranges.slmap");
  SaveMap(SmallMls(), good_mls);
  const std::vector<char> mls = ReadBytes(good_mls);
  const fs::path bad = TempPath("bad_ranges.slmap");
  {
    std::vector<char> b = mls;
    FixCrc(b);  // the helper itself leaves a good file good
    WriteBytes(bad, b);
    EXPECT_NO_THROW(LoadMap(bad));
  }
  for (int offset : {76, 88}) {
    std::vector<char> b = mls;
    b[offset] = 1;
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "reserved");
  }
  for (double cell : {5e-324, 1e-6, 1e6, std::numeric_limits<double>::infinity()}) {
    std::vector<char> b = mls;
    std::memcpy(b.data() + 16, &cell, sizeof(cell));
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "cell size");
  }
  for (double origin : {1e300, -1e300, 2e7}) {
    for (int offset : {24, 32}) {
      std::vector<char> b = mls;
      std::memcpy(b.data() + offset, &origin, sizeof(origin));
      FixCrc(b);
      WriteBytes(bad, b);
      ExpectBadFile(bad, "key 'origin'");
    }
  }
  {
    std::vector<char> b = mls;
    const float clearance = std::numeric_limits<float>::infinity();
    std::memcpy(b.data() + 68, &clearance, sizeof(clearance));
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "clearance_m");
  }
  // The first patch's variance (payload: cells + 1 offsets, then 12-byte patches z, depth, variance).
  const MlsMap small = SmallMls();
  const std::size_t first_patch = kMapFileHeaderBytes + (small.grid().NumCells() + 1) * sizeof(uint32_t);
  for (float variance : {std::numeric_limits<float>::infinity(), -1.0f, 1e9f}) {
    std::vector<char> b = mls;
    std::memcpy(b.data() + first_patch + 8, &variance, sizeof(variance));
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "out-of-range");
  }
  {
    std::vector<char> b = mls;
    const float z = 1e30f;
    std::memcpy(b.data() + first_patch, &z, sizeof(z));
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "out-of-range");
  }

  const fs::path good_elevation = TempPath("good_ranges_e.slmap");
  SaveMap(SmallElevation(), good_elevation);
  const std::vector<char> elevation = ReadBytes(good_elevation);
  {
    std::vector<char> b = elevation;
    const float h = 1e30f;
    std::memcpy(b.data() + kMapFileHeaderBytes + 4 * sizeof(float), &h, sizeof(h));
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "beyond");
  }
  {
    std::vector<char> b = elevation;
    const float gap = 0.5f;
    std::memcpy(b.data() + 64, &gap, sizeof(gap));
    FixCrc(b);
    WriteBytes(bad, b);
    ExpectBadFile(bad, "must be 0");
  }
}

// Format version 2 (MLS face boxes, builder v5): the boxes round-trip and the casts with them; a map without
// them is still written as version 1, which loads as before; a version-1 header with a face-box count, a
// version 3 and a face box outside the grid are InputErrors naming the file and the key.
TEST(MapIoTest, FaceBoxesRoundTripInVersion2AndVersion1FilesStillLoad) {
  const MlsMap small = SmallMls();
  const std::vector<MlsFaceBox> boxes{{2, 100, 200, 30, 255, -0.05f}, {20, 100, 255, 0, 255, -1.0f}};
  const MlsMap map(small.grid(), small.params(), small.cell_offsets(), small.patches(), boxes);
  const fs::path path = TempPath("faces.slmap");
  SaveMap(map, path);
  const LoadedMap loaded = LoadMapWithInfo(path);
  EXPECT_EQ(loaded.info.version, 2u);
  EXPECT_EQ(loaded.info.num_face_boxes, 2u);
  const auto& back = dynamic_cast<const MlsMap&>(*loaded.map);
  ASSERT_EQ(back.face_boxes().size(), boxes.size());
  EXPECT_EQ(std::memcmp(back.face_boxes().data(), boxes.data(), boxes.size() * sizeof(MlsFaceBox)), 0);
  const Eigen::Vector3d o(-3.3, 4.05, 0.015), d(1, 0, 0);  // along row 0, into cell 2's sub-box
  EXPECT_EQ(back.Cast(o, d, 10.0), map.Cast(o, d, 10.0));
  EXPECT_NE(map.Cast(o, d, 10.0), small.Cast(o, d, 10.0));

  const fs::path old_path = TempPath("no_faces.slmap");
  SaveMap(small, old_path);
  EXPECT_EQ(LoadMapWithInfo(old_path).info.version, 1u);

  const std::vector<char> bytes = ReadBytes(path);
  const fs::path bad = TempPath("bad_faces.slmap");
  std::vector<char> b = bytes;
  const uint32_t v1 = 1;
  std::memcpy(b.data() + 8, &v1, sizeof(v1));
  FixCrc(b);
  WriteBytes(bad, b);
  ExpectBadFile(bad, "reserved");
  b = bytes;
  const uint32_t v3 = 3;
  std::memcpy(b.data() + 8, &v3, sizeof(v3));
  FixCrc(b);
  WriteBytes(bad, b);
  ExpectBadFile(bad, "version 3");
  b = bytes;
  const uint32_t outside = 100000;
  std::memcpy(b.data() + b.size() - 16, &outside, sizeof(outside));  // the last box's cell
  FixCrc(b);
  WriteBytes(bad, b);
  ExpectBadFile(bad, "key 'face_boxes'");
  b = bytes;
  b.resize(b.size() - 16);  // a box missing
  WriteBytes(bad, b);
  ExpectBadFile(bad, "payload");
}

TEST(MapIoTest, PreviewMarksMultiLevelCells) {
  const MlsMap map = SmallMls();
  const fs::path png = TempPath("preview.png");
  WriteMapPreviewPng(map, png);
  const cv::Mat image = cv::imread(png.string());
  ASSERT_EQ(image.cols, 7);
  ASSERT_EQ(image.rows, 5);
  // Cell 0 = (0, 0) has two patches: bottom-left pixel is magenta (BGR 255, 0, 255); cell 1 has one.
  EXPECT_EQ(image.at<cv::Vec3b>(4, 0), cv::Vec3b(255, 0, 255));
  EXPECT_NE(image.at<cv::Vec3b>(4, 1), cv::Vec3b(255, 0, 255));
  // Cell 11 = (4, 1) is unknown: dark grey.
  EXPECT_EQ(image.at<cv::Vec3b>(3, 4), cv::Vec3b(40, 40, 40));
}

}  // namespace
}  // namespace simloc
