// libFuzzer target: map files (localizer/map/map_io.h). The input is the bytes of a .slmap file, read through
// LoadMapFromBytes, the same checks LoadMap makes after reading the file. Because a random mutation almost
// never keeps the CRC-32 right, every other input has its checksum recomputed first (chosen by the input's
// last byte), so that the header and payload value checks and the map constructors are reached too. A map that
// loads is then queried once (a cast and a ground lookup) to touch its pyramid. Each load must succeed or throw
// InputError (tests/fuzz/fuzz_support.h). Run: scripts/fuzz map_reader SECONDS.
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "localizer/map/map_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<unsigned char> bytes(data, data + size);
  constexpr std::size_t kCrcOffset = 92;  // docs/formats.md, "Map files": CRC-32 of bytes 0..91 and the payload
  if (size > simloc::kMapFileHeaderBytes && (data[size - 1] & 1) != 0) {
    uLong crc = crc32(0L, Z_NULL, 0);
    crc = crc32_z(crc, bytes.data(), kCrcOffset);
    crc = crc32_z(crc, bytes.data() + simloc::kMapFileHeaderBytes, size - simloc::kMapFileHeaderBytes);
    const uint32_t value = static_cast<uint32_t>(crc);
    std::memcpy(bytes.data() + kCrcOffset, &value, sizeof(value));
  }
  simloc::fuzz::AcceptOrInputError([&] {
    const simloc::LoadedMap loaded = simloc::LoadMapFromBytes(bytes, "fuzz_input.slmap");
    const simloc::Map& map = *loaded.map;
    const simloc::MapBounds b = map.Bounds();
    const double x = 0.5 * (b.min_x_m + b.max_x_m), y = 0.5 * (b.min_y_m + b.max_y_m);
    map.GroundHeights(x, y);
    map.Cast({x, y, 2.0}, {0.6, 0.0, -0.8}, 50.0);
  });
  return 0;
}
