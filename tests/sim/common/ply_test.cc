#include "sim/common/ply.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "localizer/common/input_error.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

namespace fs = std::filesystem;

class PlyTest : public ::testing::Test {
 protected:

  fs::path Write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }
  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // The reason of the InputError that ReadPly(path) throws, checking that it names the file.
  static std::string ReadError(const fs::path& path) {
    try {
      ReadPly(path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      return e.reason();
    }
    ADD_FAILURE() << "ReadPly(" << path << ") did not throw";
    return "";
  }
  template <typename T>
  static std::string Bytes(const T& v) {
    return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
  }

  simloc::test_support::ScopedTempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

PlyMesh ColouredTriangles() {
  PlyMesh m;
  m.comment = "two triangles";
  m.vertices_m = {{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.5f}, {1.f, 1.f, -2.25f}};
  m.with_colors = true;
  m.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {7, 8, 9}};
  m.with_faces = true;
  m.faces = {{0, 1, 2}, {1, 3, 2}};
  return m;
}

TEST_F(PlyTest, HeaderOfAColouredMeshIsTheFormatTheWorldExportAlwaysHad) {
  EXPECT_EQ(PlyHeader(ColouredTriangles(), 4, 2),
            "ply\nformat binary_little_endian 1.0\ncomment two triangles\nelement vertex 4\nproperty float x\n"
            "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 2\nproperty list uchar uint vertex_indices\nend_header\n");
}

TEST_F(PlyTest, BodyIsPackedLittleEndianVerticesThenFaces) {
  const PlyMesh m = ColouredTriangles();
  WritePly(dir_ / "m.ply", m);
  const std::string bytes = Read(dir_ / "m.ply");
  const std::string header = PlyHeader(m, 4, 2);
  ASSERT_EQ(bytes.size(), header.size() + 4 * (12 + 3) + 2 * (1 + 12));
  std::string expected = header;
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) expected += Bytes(m.vertices_m[i][k]);
    expected += std::string(reinterpret_cast<const char*>(m.colors[i].data()), 3);
  }
  for (const auto& f : m.faces) {
    expected += '\x03';
    for (const uint32_t id : f) expected += Bytes(id);
  }
  EXPECT_EQ(bytes, expected);
}

TEST_F(PlyTest, ColouredMeshRoundTrips) {
  const PlyMesh m = ColouredTriangles();
  WritePly(dir_ / "m.ply", m);
  const PlyMesh back = ReadPly(dir_ / "m.ply");
  EXPECT_EQ(back.vertices_m, m.vertices_m);
  EXPECT_TRUE(back.with_colors);
  EXPECT_EQ(back.colors, m.colors);
  EXPECT_TRUE(back.with_faces);
  EXPECT_EQ(back.faces, m.faces);
}

TEST_F(PlyTest, PlainCloudRoundTripsWithoutColoursOrFaces) {
  PlyMesh m;
  m.vertices_m = {{1.5f, -2.f, 3.f}, {1e-7f, 4e6f, -0.f}};
  WritePly(dir_ / "c.ply", m);
  EXPECT_EQ(Read(dir_ / "c.ply").find("comment"), std::string::npos);
  const PlyMesh back = ReadPly(dir_ / "c.ply");
  EXPECT_EQ(back.vertices_m, m.vertices_m);
  EXPECT_FALSE(back.with_colors);
  EXPECT_FALSE(back.with_faces);
  EXPECT_EQ(ReadPlyPoints(dir_ / "c.ply"), m.vertices_m);
}

TEST_F(PlyTest, StreamWritesTheCountInTheHeaderAndTheLabelAfterEachPoint) {
  {
    PlyPointStream s(dir_ / "p.ply", "scan points", "scan");
    s.Add({1.f, 2.f, 3.f}, 0);
    s.Add({4.f, 5.f, 6.f}, 7);
    EXPECT_FALSE(fs::exists(dir_ / "p.ply")) << "nothing under the final name before Commit()";
    s.Commit();
    EXPECT_EQ(s.count(), 2);
  }
  PlyMesh layout;
  layout.comment = "scan points";
  layout.label_name = "scan";
  std::string expected = PlyHeader(layout, 2, 0);
  EXPECT_NE(expected.find("property uint scan\nend_header\n"), std::string::npos) << expected;
  for (const float f : {1.f, 2.f, 3.f}) expected += Bytes(f);
  expected += Bytes(uint32_t{0});
  for (const float f : {4.f, 5.f, 6.f}) expected += Bytes(f);
  expected += Bytes(uint32_t{7});
  EXPECT_EQ(Read(dir_ / "p.ply"), expected);
  EXPECT_EQ(ReadPlyPoints(dir_ / "p.ply"), (std::vector<Eigen::Vector3f>{{1.f, 2.f, 3.f}, {4.f, 5.f, 6.f}}));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1) << "the body temporary must be gone";
}

TEST_F(PlyTest, EmptyStreamIsAValidFileWithZeroVertices) {
  {
    PlyPointStream s(dir_ / "e.ply", "", "scan");
    s.Commit();
  }
  EXPECT_TRUE(ReadPly(dir_ / "e.ply").vertices_m.empty());
}

TEST_F(PlyTest, StreamWithoutCommitLeavesNothing) {
  {
    PlyPointStream s(dir_ / "p.ply", "", "");
    s.Add({1.f, 2.f, 3.f});
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(PlyTest, ReadsAsciiWithDoublesExtraPropertiesAndQuads) {
  const fs::path p = Write("a.ply",
                           "ply\r\nformat ascii 1.0\r\ncomment from elsewhere\r\nelement vertex 3\r\n"
                           "property double x\r\nproperty double y\r\nproperty double z\r\nproperty float intensity\r\n"
                           "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\nend_header\r\n"
                           "0.5 1 2 9\r\n-1 -2 -3.25 9\r\n4 5 6 9\r\n0 1\r\n");
  const PlyMesh m = ReadPly(p);
  EXPECT_EQ(m.vertices_m, (std::vector<Eigen::Vector3f>{{0.5f, 1.f, 2.f}, {-1.f, -2.f, -3.25f}, {4.f, 5.f, 6.f}}));
  EXPECT_FALSE(m.with_colors);
  EXPECT_FALSE(m.with_faces);
}

TEST_F(PlyTest, BadFilesAreInputErrorsThatSayWhatIsWrong) {
  const std::string xyz = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string bin = "ply\nformat binary_little_endian 1.0\n";
  EXPECT_NE(ReadError(dir_ / "missing.ply").find("cannot open"), std::string::npos);
  EXPECT_NE(ReadError(Write("magic.ply", "PLY?\n")).find("not a PLY file"), std::string::npos);
  EXPECT_NE(ReadError(Write("be.ply", "ply\nformat binary_big_endian 1.0\n" + xyz + "end_header\n"))
                .find("unsupported PLY format 'binary_big_endian'"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("noend.ply", bin + xyz)).find("end_header"), std::string::npos);
  EXPECT_NE(ReadError(Write("noz.ply", bin + "element vertex 1\nproperty float x\nproperty float y\nend_header\n"))
                .find("no x, y, z"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("type.ply", bin + "element vertex 1\nproperty half x\nend_header\n"))
                .find("unknown PLY type 'half'"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("order.ply", bin + "element face 0\nproperty list uchar uint vertex_indices\n" + xyz +
                                             "end_header\n"))
                .find("vertex element must come first"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("short.ply", bin + xyz + "end_header\n" + std::string(12, '\0') + "ab"))
                .find("ends early, in vertex 1 of 2"),
            std::string::npos);
  const std::string two_vertices = bin + xyz + "element face 1\nproperty list uchar uint vertex_indices\nend_header\n" +
                                   std::string(24, '\0');
  EXPECT_NE(ReadError(Write("quad.ply", two_vertices + '\x04' + std::string(16, '\0'))).find("only triangles"),
            std::string::npos);
  std::string bad_index = two_vertices + '\x03';
  for (const uint32_t id : {0u, 1u, 2u}) bad_index += Bytes(id);
  EXPECT_NE(ReadError(Write("index.ply", bad_index)).find("refers to vertex 2 of 2"), std::string::npos);
}

TEST_F(PlyTest, HeaderErrorsCarryTheirLine) {
  const fs::path p = Write("l.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n");
  try {
    ReadPly(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
  }
}

TEST_F(PlyTest, LayoutMismatchIsAProgrammerError) {
  PlyMesh m = ColouredTriangles();
  m.colors.pop_back();
  EXPECT_THROW(WritePly(dir_ / "x.ply", m), std::invalid_argument);
  m = ColouredTriangles();
  m.faces.push_back({0, 1, 4});
  EXPECT_THROW(WritePly(dir_ / "x.ply", m), std::invalid_argument);
  m = ColouredTriangles();
  m.with_faces = false;
  EXPECT_THROW(WritePly(dir_ / "x.ply", m), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(PlyTest, UnwritableFolderIsAnInputErrorWithTheKey) {
  try {
    WritePly(dir_ / "no" / "x.ply", ColouredTriangles(), "--out");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_EQ(e.file(), (dir_ / "no" / "x.ply").string());
  }
}

}  // namespace
}  // namespace simloc::sim
