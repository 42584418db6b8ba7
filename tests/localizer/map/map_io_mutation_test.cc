// A fixed-seed mutation test over the map reader (issue 14's fuzzing inside the default suite; the libFuzzer
// target is tests/fuzz/map_reader_fuzz.cc): good MLS and elevation map files are damaged (bytes flipped, cut,
// appended, words swapped, header fields and payload words overwritten with extreme values: zero, negative and
// denormal cell sizes, origins of +-1e300, NaN and infinite variances and heights, huge counts, non-zero reserved
// bytes) and, for most mutants, the CRC-32 is recomputed so that the value checks behind it are reached. Each
// mutant must load or throw InputError naming the file; a map that loads must answer a cast and a ground query.
// Any other exception, a crash or a hang fails the test (and the asan preset checks the memory accesses).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/map/elevation_map.h"
#include "localizer/map/map_io.h"
#include "localizer/map/mls_map.h"
#include "tests/test_support/temp_dir.h"

namespace simloc {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

constexpr std::size_t kCrcOffset = 92;  // docs/formats.md, "Map files"
const char* const kName = "mutant.slmap";

MlsMap SmallMls() {
  MapGrid grid{0.25, -2.0, 3.0, 6, 5};
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    cells[c].push_back({0.02f * c, 0.1f, 0.003f});
    if (c % 4 == 1) cells[c].push_back({3.0f + 0.01f * c, 0.4f, 0.02f});
  }
  cells[7].clear();
  return MlsMap::FromCells(grid, MlsMapParams{}, cells);
}

ElevationMap SmallElevation() {
  MapGrid grid{0.5, 1.0, -2.0, 5, 4};
  std::vector<float> h(grid.NumCells());
  for (std::size_t c = 0; c < h.size(); ++c) h[c] = 0.05f * c;
  h[3] = std::numeric_limits<float>::quiet_NaN();
  return ElevationMap(grid, h);
}

Bytes FileBytes(const Map& map, const std::string& name) {
  const fs::path path = test_support::ProcessTempDir() / name;
  SaveMap(map, path);
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void FixCrc(Bytes& b) {
  if (b.size() < kMapFileHeaderBytes) return;
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32_z(crc, b.data(), kCrcOffset);
  crc = crc32_z(crc, b.data() + kMapFileHeaderBytes, b.size() - kMapFileHeaderBytes);
  const uint32_t value = static_cast<uint32_t>(crc);
  std::memcpy(b.data() + kCrcOffset, &value, sizeof(value));
}

template <typename T>
void Put(Bytes& b, std::size_t offset, T value) {
  if (offset + sizeof(T) <= b.size()) std::memcpy(b.data() + offset, &value, sizeof(T));
}

// One mutant of `good` (portable draws: raw 64-bit values and modulo only).
Bytes Mutate(const Bytes& good, std::mt19937_64& rng) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const double kDoubles[] = {0.0, -0.0, 5e-324, 1e-300, 1e-6, -0.25, 1e6, 1e300, -1e300, 2e7, kInf, -kInf,
                                    std::numeric_limits<double>::quiet_NaN()};
  static const float kFloats[] = {0.0f, -0.0f, 1e-45f, -1.0f, 1e9f, 1e30f, -1e30f, 1e38f,
                                  std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                                  std::numeric_limits<float>::quiet_NaN()};
  static const uint64_t kWords[] = {0, 1, 2, 7, 0xFF, 1ull << 31, (1ull << 32) - 1, 1ull << 32, 1ull << 63,
                                    ~0ull};
  auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  Bytes b = good;
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < edits; ++k) {
    switch (rng() % 9) {
      case 0:  // flip a byte
        if (!b.empty()) b[pick(b.size())] ^= static_cast<unsigned char>(1 + rng() % 255);
        break;
      case 1:  // cut the file
        b.resize(pick(b.size() + 1));
        break;
      case 2:  // append bytes
        for (std::size_t n = 1 + pick(16); n > 0; --n) b.push_back(static_cast<unsigned char>(rng()));
        break;
      case 3: {  // a header double (cell size, origins) becomes an extreme value
        static const std::size_t kAt[] = {16, 24, 32};
        Put<double>(b, kAt[pick(3)], kDoubles[pick(std::size(kDoubles))]);
        break;
      }
      case 4: {  // a header integer (version, header size, cols, rows, counts, reserved, payload size)
        static const std::size_t kAt32[] = {8, 12, 40, 44, 76, 88};
        static const std::size_t kAt64[] = {48, 56, 80};
        if (rng() % 2) Put<uint32_t>(b, kAt32[pick(6)], static_cast<uint32_t>(kWords[pick(std::size(kWords))]));
        else Put<uint64_t>(b, kAt64[pick(3)], kWords[pick(std::size(kWords))]);
        break;
      }
      case 5: {  // an MLS parameter float
        static const std::size_t kAt[] = {64, 68, 72};
        Put<float>(b, kAt[pick(3)], kFloats[pick(std::size(kFloats))]);
        break;
      }
      case 6:  // a payload float (a patch's z, depth or variance; an elevation height) becomes extreme
        if (b.size() > kMapFileHeaderBytes + 4)
          Put<float>(b, kMapFileHeaderBytes + 4 * pick((b.size() - kMapFileHeaderBytes) / 4),
                     kFloats[pick(std::size(kFloats))]);
        break;
      case 7:  // a payload word (an MLS cell offset) becomes a small or huge integer
        if (b.size() > kMapFileHeaderBytes + 4)
          Put<uint32_t>(b, kMapFileHeaderBytes + 4 * pick((b.size() - kMapFileHeaderBytes) / 4),
                        static_cast<uint32_t>(kWords[pick(std::size(kWords))]));
        break;
      default:  // swap two payload words
        if (b.size() > kMapFileHeaderBytes + 8) {
          const std::size_t words = (b.size() - kMapFileHeaderBytes) / 4;
          const std::size_t i = kMapFileHeaderBytes + 4 * pick(words), j = kMapFileHeaderBytes + 4 * pick(words);
          for (int n = 0; n < 4; ++n) std::swap(b[i + n], b[j + n]);
        }
        break;
    }
  }
  if (rng() % 4 != 0) FixCrc(b);  // most mutants get past the checksum to the value checks
  return b;
}

struct Tally {
  int loaded = 0, errors = 0;
  std::map<std::string, int> by_key;
};

Tally LoadMutants(const Bytes& good, uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  Tally t;
  for (int i = 0; i < count; ++i) {
    const Bytes mutant = Mutate(good, rng);
    try {
      const LoadedMap loaded = LoadMapFromBytes(mutant, kName);
      ++t.loaded;
      const MapBounds b = loaded.map->Bounds();
      const double x = 0.5 * (b.min_x_m + b.max_x_m), y = 0.5 * (b.min_y_m + b.max_y_m);
      loaded.map->GroundHeights(x, y);
      const std::optional<double> r = loaded.map->Cast({x, y, 5.0}, {0.6, 0.0, -0.8}, 30.0);
      if (r) {
        EXPECT_TRUE(std::isfinite(*r) && *r >= 0.0) << "mutant " << i;
      }
    } catch (const InputError& e) {
      ++t.errors;
      ++t.by_key[e.key()];
      EXPECT_EQ(e.file(), kName) << "mutant " << i << ": " << e.what();
      EXPECT_FALSE(e.key().empty() && e.reason().empty()) << "mutant " << i;
      EXPECT_LT(std::string(e.what()).size(), 2000u) << "mutant " << i;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << i << " threw " << typeid(e).name() << ": " << e.what();
    }
  }
  return t;
}

constexpr int kMutants = 3000;

TEST(MapIoMutationTest, MlsReaderOnlyThrowsInputError) {
  const Bytes good = FileBytes(SmallMls(), "good_mls.slmap");
  ASSERT_NO_THROW(LoadMapFromBytes(good, kName));
  const Tally t = LoadMutants(good, 14, kMutants);
  EXPECT_EQ(t.loaded + t.errors, kMutants);
  // The mutants reach the checks behind the checksum: cell size, origin, reserved bytes, counts, patch values and
  // cell offsets, not only "checksum mismatch".
  for (const char* key : {"crc32", "cell_m", "origin", "reserved", "dims", "payload_bytes", "payload", "patches",
                          "offsets", "clearance_m"})
    EXPECT_GT(t.by_key.count(key), 0u) << "no mutant was rejected with key '" << key << "'";
  EXPECT_GT(t.loaded, 0);  // some damage is harmless (a patch moved within its range)
}

TEST(MapIoMutationTest, ElevationReaderOnlyThrowsInputError) {
  const Bytes good = FileBytes(SmallElevation(), "good_elevation.slmap");
  ASSERT_NO_THROW(LoadMapFromBytes(good, kName));
  const Tally t = LoadMutants(good, 15, kMutants);
  EXPECT_EQ(t.loaded + t.errors, kMutants);
  for (const char* key : {"crc32", "cell_m", "origin", "reserved", "heights", "num_patches", "gap_threshold_m"})
    EXPECT_GT(t.by_key.count(key), 0u) << "no mutant was rejected with key '" << key << "'";
  EXPECT_GT(t.loaded, 0);
}

// The seed maps of the libFuzzer target (tests/data/maps/README.md) stay readable, and survive the mutants too.
TEST(MapIoMutationTest, ShippedSeedMapsLoadAndTheirMutantsOnlyThrowInputError) {
  const fs::path dir = fs::path(SIMLOC_DATA_DIR) / "tests" / "data" / "maps";
  int seeds = 0;
  for (const char* name : {"mls_geometry.slmap", "elevation_aerial.slmap"}) {
    const LoadedMap loaded = LoadMapWithInfo(dir / name);
    EXPECT_EQ(loaded.info.cols, 16) << name;
    std::ifstream in(dir / name, std::ios::binary);
    const Bytes good{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const Tally t = LoadMutants(good, 16 + seeds++, kMutants / 4);
    EXPECT_GT(t.errors, 0) << name;
  }
}

}  // namespace
}  // namespace simloc
