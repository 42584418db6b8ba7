#include "sim/common/ply.h"

#include <bit>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "localizer/common/atomic_file.h"
#include "localizer/common/input_error.h"

namespace simloc::sim {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY bodies are written little-endian as-is");

void CheckLayout(const PlyMesh& mesh) {
  const std::size_t n = mesh.vertices_m.size();
  if (mesh.colors.size() != (mesh.with_colors ? n : 0)) {
    throw std::invalid_argument("PlyMesh: with_colors needs one colour per vertex, and no colours without it");
  }
  if (mesh.label_name.empty() ? !mesh.labels.empty() : mesh.labels.size() != n) {
    throw std::invalid_argument("PlyMesh: labels need a label_name and one value per vertex");
  }
  if (!mesh.with_faces && !mesh.faces.empty()) throw std::invalid_argument("PlyMesh: faces without with_faces");
  for (const auto& f : mesh.faces) {
    for (const uint32_t i : f) {
      if (i >= n) throw std::invalid_argument("PlyMesh: face index " + std::to_string(i) + " out of range");
    }
  }
}

// Byte sizes of the PLY scalar types, old and new names.
const std::map<std::string, int>& ScalarSizes() {
  static const std::map<std::string, int> sizes = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},  {"uint8", 1},  {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},   {"uint", 4},   {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  return sizes;
}

struct Property {
  std::string type, name;
  std::string count_type;  // non-empty for a list property
};
struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> props;
};

// Reads the body of one PLY file, value by value, in either encoding.
class BodyReader {
 public:
  BodyReader(std::istream& in, bool binary) : in_(in), binary_(binary) {}

  std::optional<double> Read(const std::string& type) {
    if (!binary_) {
      double v;
      if (!(in_ >> v)) return std::nullopt;
      return v;
    }
    char buf[8];
    if (!in_.read(buf, ScalarSizes().at(type))) return std::nullopt;
    auto get = [&](auto tag) {
      decltype(tag) x;
      std::memcpy(&x, buf, sizeof(x));
      return static_cast<double>(x);
    };
    if (type == "float" || type == "float32") return get(float{});
    if (type == "double" || type == "float64") return get(double{});
    if (type == "char" || type == "int8") return get(int8_t{});
    if (type == "uchar" || type == "uint8") return get(uint8_t{});
    if (type == "short" || type == "int16") return get(int16_t{});
    if (type == "ushort" || type == "uint16") return get(uint16_t{});
    if (type == "int" || type == "int32") return get(int32_t{});
    return get(uint32_t{});
  }

 private:
  std::istream& in_;
  bool binary_;
};

}  // namespace

std::string PlyHeader(const PlyMesh& layout, std::size_t vertices, std::size_t faces) {
  std::ostringstream h;
  h << "ply\nformat binary_little_endian 1.0\n";
  if (!layout.comment.empty()) h << "comment " << layout.comment << "\n";
  h << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (layout.with_colors) h << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (!layout.label_name.empty()) h << "property uint " << layout.label_name << "\n";
  if (layout.with_faces) h << "element face " << faces << "\nproperty list uchar uint vertex_indices\n";
  h << "end_header\n";
  return h.str();
}

void WritePly(const std::filesystem::path& path, const PlyMesh& mesh, const std::string& key) {
  CheckLayout(mesh);
  AtomicFile file(path, key);
  file.out() << PlyHeader(mesh, mesh.vertices_m.size(), mesh.faces.size());
  const bool packed = !mesh.with_colors && mesh.label_name.empty();
  if (packed) {
    // Three packed floats per vertex: the vector's memory is the body.
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    file.Write(mesh.vertices_m.data(), mesh.vertices_m.size() * sizeof(Eigen::Vector3f));
  } else {
    for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
      file.Write(mesh.vertices_m[i].data(), 3 * sizeof(float));
      if (mesh.with_colors) file.Write(mesh.colors[i].data(), 3);
      if (!mesh.label_name.empty()) file.Put<uint32_t>(mesh.labels[i]);
    }
  }
  for (const auto& f : mesh.faces) {
    file.Put<uint8_t>(3);
    file.Write(f.data(), sizeof(f));
  }
  file.Commit();
}

PlyPointStream::PlyPointStream(std::filesystem::path path, std::string comment, std::string label_name,
                               std::string key)
    : path_(std::move(path)), body_path_(UniqueTempPath(path_)), key_(std::move(key)) {
  layout_.comment = std::move(comment);
  layout_.label_name = std::move(label_name);
  body_.open(body_path_, std::ios::binary | std::ios::trunc);
  if (!body_) throw InputError(path_.string(), 0, key_, "cannot open the file for writing");
}

PlyPointStream::~PlyPointStream() {
  body_.close();
  std::error_code ec;
  std::filesystem::remove(body_path_, ec);
}

void PlyPointStream::Add(const Eigen::Vector3f& p_m, uint32_t label) {
  body_.write(reinterpret_cast<const char*>(p_m.data()), 3 * sizeof(float));
  if (!layout_.label_name.empty()) body_.write(reinterpret_cast<const char*>(&label), sizeof(label));
  ++count_;
}

void PlyPointStream::Commit() {
  // The vertex count goes in the header, so the header is written last, in front of the finished body.
  body_.flush();
  const bool body_ok = static_cast<bool>(body_);
  body_.close();
  if (!body_ok) throw InputError(path_.string(), 0, key_, "writing the file failed (disk full?)");
  AtomicFile file(path_, key_);
  file.out() << PlyHeader(layout_, static_cast<std::size_t>(count_), 0);
  std::ifstream body(body_path_, std::ios::binary);
  if (count_ > 0) file.out() << body.rdbuf();  // streaming an empty rdbuf would set failbit
  file.Commit();
}

PlyMesh ReadPly(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open the PLY file");
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& reason) { throw InputError(path.string(), line_no, "", reason); };
  std::getline(in, line);
  ++line_no;
  if (line.rfind("ply", 0) != 0) fail("not a PLY file (no 'ply' magic)");
  bool binary = false, have_format = false, ended = false;
  std::vector<Element> elements;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "end_header") {
      ended = true;
      break;
    }
    if (word == "format") {
      std::string format;
      ls >> format;
      if (format == "binary_little_endian") binary = true;
      else if (format != "ascii") fail("unsupported PLY format '" + format + "'");
      have_format = true;
    } else if (word == "element") {
      Element e;
      if (!(ls >> e.name >> e.count)) fail("an element needs a name and a count");
      if (elements.empty() && e.name != "vertex") fail("the vertex element must come first");
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail("a property before any element");
      Property p;
      ls >> p.type;
      if (p.type == "list") {
        ls >> p.count_type >> p.type;
        if (!ScalarSizes().count(p.count_type)) fail("unknown PLY type '" + p.count_type + "'");
        if (elements.back().name == "vertex") fail("list properties in the vertex element are not supported");
      }
      ls >> p.name;
      if (!ScalarSizes().count(p.type)) fail("unknown PLY type '" + p.type + "'");
      elements.back().props.push_back(p);
    } else if (word != "comment" && word != "obj_info" && !word.empty()) {
      fail("unknown PLY header line '" + word + "'");
    }
  }
  if (!ended) fail("the header has no end_header");
  if (!have_format) fail("the header has no format line");
  if (elements.empty()) fail("no vertex element");

  const Element& vertex = elements.front();
  std::map<std::string, int> index;
  for (std::size_t k = 0; k < vertex.props.size(); ++k) index[vertex.props[k].name] = static_cast<int>(k);
  if (!index.count("x") || !index.count("y") || !index.count("z")) fail("the vertices have no x, y, z properties");
  PlyMesh mesh;
  mesh.with_colors = index.count("red") && index.count("green") && index.count("blue");
  BodyReader body(in, binary);
  const std::string ends = "the file ends early";
  auto value = [&](const std::string& type, const std::string& where) {
    const std::optional<double> v = body.Read(type);
    if (!v) fail(ends + ", in " + where);
    return *v;
  };
  mesh.vertices_m.reserve(std::min<std::size_t>(vertex.count, 100000000));
  std::vector<double> values(vertex.props.size());
  for (std::size_t v = 0; v < vertex.count; ++v) {
    const std::string where = "vertex " + std::to_string(v) + " of " + std::to_string(vertex.count);
    for (std::size_t k = 0; k < vertex.props.size(); ++k) values[k] = value(vertex.props[k].type, where);
    mesh.vertices_m.emplace_back(values[index["x"]], values[index["y"]], values[index["z"]]);
    if (mesh.with_colors) {
      mesh.colors.push_back({static_cast<uint8_t>(values[index["red"]]), static_cast<uint8_t>(values[index["green"]]),
                             static_cast<uint8_t>(values[index["blue"]])});
    }
  }
  for (std::size_t e = 1; e < elements.size(); ++e) {
    const Element& el = elements[e];
    const bool faces = el.name == "face";
    mesh.with_faces = mesh.with_faces || faces;
    for (std::size_t i = 0; i < el.count; ++i) {
      const std::string where = el.name + " " + std::to_string(i) + " of " + std::to_string(el.count);
      for (const Property& p : el.props) {
        if (p.count_type.empty()) {
          value(p.type, where);
          continue;
        }
        const double n = value(p.count_type, where);
        const bool indices = faces && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (indices && n != 3) fail("face " + std::to_string(i) + " has " + std::to_string(static_cast<long>(n)) +
                                    " vertices; only triangles are supported");
        std::array<uint32_t, 3> face{};
        for (int k = 0; k < static_cast<int>(n); ++k) {
          const double id = value(p.type, where);
          if (!indices) continue;
          if (id < 0 || id >= static_cast<double>(mesh.vertices_m.size())) {
            fail("face " + std::to_string(i) + " refers to vertex " + std::to_string(static_cast<long>(id)) +
                 " of " + std::to_string(mesh.vertices_m.size()));
          }
          face[k] = static_cast<uint32_t>(id);
        }
        if (indices) mesh.faces.push_back(face);
      }
    }
  }
  return mesh;
}

std::vector<Eigen::Vector3f> ReadPlyPoints(const std::filesystem::path& path) {
  return ReadPly(path).vertices_m;
}

}  // namespace simloc::sim
