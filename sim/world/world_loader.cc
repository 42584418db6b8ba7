// World loader: world YAML -> WorldDescription, expanding composites and scatter into primitives
// (format: docs/formats.md, "World files").
#include "sim/world/world_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <set>

#include "sim/world/internal/world_terrain.h"
#include "sim/world/walking_people.h"
#include "sim/common/yaml_reader.h"

namespace simloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr long kMaxTerrainSamples = 40'000'000;  // ~160 MB of floats: refuse larger grids instead of dying
constexpr int kMaxScatterCount = 20'000;
constexpr int kMaxRepeat = 1000;  // boards in a shelf, pillars per side, canopy spheres, ...
// Physically sensible ranges (docs/formats.md, "Value ranges"): a size or length is 1 mm .. 10 km, a height
// or z is within 10 km of 0, a position within 100 km of the origin, a terrain cell 1 cm .. 100 m. An object may
// reach at most kMaxOutsideTerrainM past the terrain's edge: the maps cover the world's bounds, so a 1e6 m box
// would otherwise fail later, in the map builder, blaming the map's cell size.
constexpr double kMinLengthM = 1e-3;
constexpr double kMaxLengthM = 1e4;
constexpr double kMaxHeightM = 1e4;
constexpr double kMaxCoordinateM = 1e5;
constexpr double kMinTerrainCellM = 0.01;
constexpr double kMaxTerrainCellM = 100.0;
constexpr double kMaxOutsideTerrainM = 100.0;

const std::vector<std::string> kTextureNames = {"none",   "brick",  "concrete", "bark",   "foliage",
                                                "grass",  "asphalt", "wood",    "carpet", "painted_wall",
                                                "poster", "metal",  "tile",     "books",  "binders",
                                                "whiteboard", "screen", "keyboard", "window_view", "sign",
                                                "carpet_tiles", "radiator", "wall_plate", "notice_board"};
const std::vector<std::string> kObjectKinds = {"box",  "cylinder", "sphere", "capsule", "tree",  "building",
                                               "bridge", "wall",   "pole",   "ramp",    "desk",  "shelf",
                                               "cabinet", "poster", "workstation", "chair", "plant", "coat_stand",
                                               "printer", "fire_extinguisher", "whiteboard", "person",
                                               "ceiling_light"};

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy_rad) {
  // Fixed X-Y-Z (roll first, yaw last): R = Rz(yaw) * Ry(pitch) * Rx(roll).
  return (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d GetColor(const YamlReader& r, std::string_view key, const Eigen::Vector3d& fallback,
                         double max_value = 1.0) {
  const std::optional<Eigen::VectorXd> v = r.OptionalVector(key, 3);
  if (!v) return fallback;
  for (int i = 0; i < 3; ++i) {
    if (!((*v)[i] >= 0.0 && (*v)[i] <= max_value)) {
      r.Fail(key, "colour components must be in [0, " + std::to_string(max_value) + "]");
    }
  }
  return *v;
}

Eigen::Vector2d GetPoint2(const YamlReader& r, std::string_view key) {
  const Eigen::VectorXd v = r.GetVector(key, 2);
  if (!(v.cwiseAbs().maxCoeff() <= kMaxCoordinateM)) r.Fail(key, "each coordinate must be in [-100000, 100000] m");
  return {v[0], v[1]};
}

std::vector<Eigen::Vector2d> GetPoints2(const YamlReader& r, std::string_view key, std::size_t min_count) {
  const YamlReader list = r.Child(key);
  if (!list.IsSequence()) r.Fail(key, "expected a list of [x, y] points");
  std::vector<Eigen::Vector2d> points;
  for (const YamlReader& item : list.Items()) {
    const std::vector<YamlReader> xy = item.IsSequence() ? item.Items() : std::vector<YamlReader>{};
    if (xy.size() != 2) item.FailHere("expected a point [x, y]");
    points.emplace_back(xy[0].As<double>(), xy[1].As<double>());
    if (!(points.back().cwiseAbs().maxCoeff() <= kMaxCoordinateM))
      item.FailHere("each coordinate must be in [-100000, 100000] m");
  }
  if (points.size() < min_count) r.Fail(key, "needs at least " + std::to_string(min_count) + " points");
  return points;
}

// A number, or a [lo, hi] range to draw from uniformly.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

Range GetPositiveRange(const YamlReader& r, std::string_view key, Range fallback) {
  if (!r.Has(key)) {
    r.Optional<std::string>(key);  // marks the key as read when it is present but null
    return fallback;
  }
  const YamlReader c = r.Child(key);
  Range range;
  if (c.IsSequence()) {
    const Eigen::VectorXd v = r.GetVector(key, 2);
    range = {v[0], v[1]};
  } else {
    const double v = c.As<double>();
    range = {v, v};
  }
  if (!(range.lo >= kMinLengthM && range.hi >= range.lo && range.hi <= kMaxLengthM))
    r.Fail(key, "expected a length or a range [lo, hi] with 0.001 <= lo <= hi <= 10000 m");
  return range;
}

// Portable uniform draws (std:: distributions differ between standard libraries).
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); }
double Draw(std::mt19937_64& rng, Range r) { return r.lo + (r.hi - r.lo) * Uniform01(rng); }

// An `include:` chain longer than this is a mistake (or a cycle through differently spelled paths).
constexpr std::size_t kMaxIncludeDepth = 8;

WorldDescription LoadWorldFile(const std::filesystem::path& file, std::vector<std::filesystem::path>& chain);

// The file `root`'s `include:` names (relative to root's file), checked against the chain of canonical paths
// of the files including it (outermost first, root's own last): it must exist, not be in the chain, and not
// nest deeper than kMaxIncludeDepth. Fails at root's `include` key.
std::filesystem::path ResolveInclude(const YamlReader& root, const std::vector<std::filesystem::path>& chain) {
  const std::string name = root.Get<std::string>("include");
  std::filesystem::path file(name);
  if (file.is_relative()) file = root.Directory() / file;
  std::error_code ec;
  if (name.empty() || !std::filesystem::is_regular_file(file, ec))
    root.Fail("include", "no world file '" + file.string() + "'");
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  std::string trail;
  for (const auto& f : chain) trail += f.filename().string() + " -> ";
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end())
    root.Fail("include", "includes itself: " + trail + canonical.filename().string());
  if (chain.size() >= kMaxIncludeDepth)
    root.Fail("include", "more than " + std::to_string(kMaxIncludeDepth) + " nested includes: " + trail + "...");
  return file;
}

class Loader {
 public:
  // chain: the canonical paths of the files including this one, outermost first (cycle detection).
  Loader(const YamlReader& root, std::vector<std::filesystem::path>* chain) : root_(root), chain_(chain) {}

  WorldDescription Load() {
    int object_index_offset = 0;
    if (root_.Has("include")) {
      // The included world, fully expanded, is the start of this one.
      world_ = LoadWorldFile(ResolveInclude(root_, *chain_), *chain_);
      included_ = true;
      object_index_offset = static_cast<int>(world_.objects.size());
    }
    world_.name = root_.Get<std::string>("name", std::filesystem::path(root_.file()).stem().string());
    if (included_) {
      // The included world's scatter and procedural terrain were drawn with its seed; a second seed here
      // could only mislead.
      if (root_.Has("seed")) root_.Fail("seed", "a world with `include:` keeps the seed of the world it includes");
    } else {
      const int64_t seed = root_.Get<int64_t>("seed", 0);
      if (seed < 0 || seed > 0xFFFFFFFFll) root_.Fail("seed", "must be in [0, 4294967295]");
      world_.seed = static_cast<uint32_t>(seed);
    }
    if (auto l = root_.OptionalChild("lighting")) ParseLighting(*l);
    ParseMaterials();
    if (auto p = root_.OptionalChild("paths")) ParsePaths(*p);
    if (!included_) {
      ParseTerrain();
    } else if (root_.Has("terrain")) {
      root_.Fail("terrain", "the terrain comes from the included world; a world with `include:` cannot replace it");
    }
    if (auto o = root_.OptionalChild("objects")) {
      const std::vector<YamlReader> items = o->Items();
      for (std::size_t i = 0; i < items.size(); ++i) ParseObject(items[i], static_cast<int>(i), object_index_offset);
    }
    if (auto s = root_.OptionalChild("scatter")) {
      const std::vector<YamlReader> items = s->Items();
      for (std::size_t i = 0; i < items.size(); ++i) ParseScatter(items[i], static_cast<int>(i));
    }
    if (auto p = root_.OptionalChild("people")) ParsePeople(*p);
    root_.Finish();
    return std::move(world_);
  }

 private:
  // ---- lighting, materials, paths ----
  void ParseLighting(const YamlReader& r) { ApplyLighting(world_.lighting, r); }

  void ParseMaterials() {
    // An included world already has its materials, the fallback first; these are added after them.
    if (!included_) {
      Material fallback;
      fallback.name = "default";
      world_.materials.push_back(fallback);
    }
    const std::optional<YamlReader> list = root_.OptionalChild("materials");
    if (!list) return;
    for (const YamlReader& r : list->Items()) {
      Material m;
      m.name = r.Get<std::string>("name");
      if (m.name.empty()) r.Fail("name", "must not be empty");
      m.color_rgb = GetColor(r, "color", m.color_rgb);
      const std::string tex = r.GetEnum("texture", kTextureNames, "none");
      m.texture = static_cast<TextureKind>(std::find(kTextureNames.begin(), kTextureNames.end(), tex) - kTextureNames.begin());
      m.texture_scale_m = r.GetInRange("texture_scale_m", kMinLengthM, kMaxLengthM, m.texture_scale_m);
      m.texture_seed = r.Get<uint32_t>("texture_seed", 0);
      m.roughness = r.GetInRange("roughness", 0.0, 1.0, m.roughness);
      m.emissive_rgb = GetColor(r, "emissive", m.emissive_rgb, 10.0);
      m.emissive_daylight = r.GetEnum("emission", {"lamp", "daylight"}, "lamp") == "daylight";
      m.casts_shadow = r.Get<bool>("casts_shadow", true);
      r.Finish();
      if (m.name == "default" && !user_default_ && !included_) {
        world_.materials[0] = m;  // the file may restyle the fallback material
        user_default_ = true;
        continue;
      }
      if (world_.FindMaterial(m.name) >= 0) r.Fail("name", "duplicate material '" + m.name + "'");
      world_.materials.push_back(m);
    }
  }

  int MaterialIndex(const YamlReader& r, std::string_view key) const {
    const std::string name = r.Get<std::string>(key);
    const int index = world_.FindMaterial(name);
    if (index < 0) r.Fail(key, "unknown material '" + name + "'");
    return index;
  }
  int MaterialIndex(const YamlReader& r, std::string_view key, int fallback) const {
    if (r.Has(key)) return MaterialIndex(r, key);
    r.Optional<std::string>(key);  // marks an explicit null as read
    return fallback;
  }

  void ParsePaths(const YamlReader& list) {
    for (const YamlReader& r : list.Items()) {
      WorldPath p;
      p.name = r.Get<std::string>("name");
      if (world_.FindPath(p.name)) r.Fail("name", "duplicate path '" + p.name + "'");
      p.points_m = GetPoints2(r, "points", 2);
      p.closed = r.Get<bool>("closed", false);
      if (p.closed && p.points_m.size() < 3) r.Fail("points", "a closed path needs at least 3 points");
      p.width_m = r.GetInRange("width_m", kMinLengthM, kMaxLengthM, p.width_m);
      p.material = MaterialIndex(r, "material", 0);
      r.Finish();
      world_.paths.push_back(std::move(p));
    }
  }

  // ---- terrain ----
  internal::GridSpec ParseGrid(const YamlReader& r, double default_cell_m) {
    internal::GridSpec g;
    const Eigen::Vector2d size = GetPoint2(r, "size");
    if (!(size.x() > 0 && size.y() > 0)) r.Fail("size", "must be positive");
    g.size_x_m = size.x();
    g.size_y_m = size.y();
    const Eigen::Vector2d origin = r.Has("origin") ? GetPoint2(r, "origin") : Eigen::Vector2d(-size / 2);
    g.origin_x_m = origin.x();
    g.origin_y_m = origin.y();
    g.cell_m = r.GetInRange("cell_m", kMinTerrainCellM, kMaxTerrainCellM, default_cell_m);
    if ((size.x() / g.cell_m + 1) * (size.y() / g.cell_m + 1) > kMaxTerrainSamples) {
      r.Fail("cell_m", "grid too fine: more than " + std::to_string(kMaxTerrainSamples) + " samples");
    }
    return g;
  }

  void ParseTerrain() {
    const std::optional<YamlReader> t = root_.OptionalChild("terrain");
    if (!t) {
      world_.terrain = internal::MakeFlatTerrain(internal::GridSpec{}, 0.0);
      return;
    }
    const int material = MaterialIndex(*t, "material", 0);
    const bool has_flat = t->Has("flat"), has_map = t->Has("heightmap"), has_proc = t->Has("procedural");
    if (has_flat + has_map + has_proc != 1) {
      t->FailHere("terrain needs exactly one of 'flat', 'heightmap' or 'procedural'");
    }
    if (has_flat) {
      const YamlReader f = t->Child("flat");
      const internal::GridSpec g = ParseGrid(f, 1.0);
      world_.terrain = internal::MakeFlatTerrain(g, f.GetInRange("height_m", -kMaxHeightM, kMaxHeightM, 0.0));
      f.Finish();
    } else if (has_map) {
      ParseHeightmap(t->Child("heightmap"));
    } else {
      const YamlReader p = t->Child("procedural");
      internal::ProceduralTerrainParams params;
      params.grid = ParseGrid(p, 0.5);
      params.base_height_m = p.GetInRange("base_height_m", -kMaxHeightM, kMaxHeightM, 0.0);
      params.seed = p.Get<uint64_t>("seed", world_.seed);
      params.max_slope_deg = p.GetInRange("max_slope_deg", 0.0, 89.0, 89.0);
      if (auto octaves = p.OptionalChild("octaves")) {
        for (const YamlReader& o : octaves->Items()) {
          internal::NoiseOctave oct;
          oct.wavelength_m = o.GetInRange("wavelength_m", kMinLengthM, kMaxLengthM);
          oct.amplitude_m = o.GetInRange("amplitude_m", 0.0, kMaxLengthM, 1.0);
          o.Finish();
          params.octaves.push_back(oct);
        }
      }
      world_.terrain = internal::GenerateProceduralTerrain(params);
      if (auto f = p.OptionalChild("flatten_paths")) {
        internal::FlattenParams fp;
        fp.margin_m = f->GetInRange("margin_m", 0.0, 100.0, fp.margin_m);
        fp.blend_m = f->GetInRange("blend_m", 0.0, 100.0, fp.blend_m);
        fp.smooth_m = f->GetInRange("smooth_m", 0.0, 1000.0, fp.smooth_m);
        fp.max_slope_deg = f->GetInRange("max_slope_deg", 0.0, 89.0, fp.max_slope_deg);
        std::vector<std::string> names;
        if (f->Has("paths")) {
          for (const YamlReader& n : f->Child("paths").Items()) {
            const std::string name = n.As<std::string>();
            if (!world_.FindPath(name)) n.FailHere("unknown path '" + name + "'");
            names.push_back(name);
          }
        } else {
          for (const WorldPath& wp : world_.paths) names.push_back(wp.name);
        }
        f->Finish();
        for (const std::string& name : names) internal::FlattenAlongPath(*world_.FindPath(name), fp, &world_.terrain);
      }
      p.Finish();
    }
    world_.terrain.material = material;
    t->Finish();
  }

  void ParseHeightmap(const YamlReader& r) {
    const std::string file = r.Get<std::string>("file");
    std::filesystem::path path(file);
    if (path.is_relative()) path = root_.Directory() / path;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) r.Fail("file", "heightmap file not found: " + path.string());
    const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (image.empty()) r.Fail("file", "cannot read heightmap image " + path.string());
    if (image.channels() != 1 || (image.depth() != CV_16U && image.depth() != CV_8U)) {
      r.Fail("file", "heightmap must be a single-channel 8- or 16-bit image (16-bit PNG recommended)");
    }
    if (image.cols < 2 || image.rows < 2) r.Fail("file", "heightmap must be at least 2 x 2 pixels");
    const double cell_m = r.GetInRange("cell_m", kMinTerrainCellM, kMaxTerrainCellM);
    const double z_min = r.GetInRange("z_min_m", -kMaxHeightM, kMaxHeightM, 0.0);
    const double z_max = r.GetInRange("z_max_m", -kMaxHeightM, kMaxHeightM);
    if (!(z_max >= z_min)) r.Fail("z_max_m", "must not be below z_min_m");
    Heightfield& hf = world_.terrain;
    hf.cols = image.cols;
    hf.rows = image.rows;
    hf.cell_m = cell_m;
    const Eigen::Vector2d extent((hf.cols - 1) * cell_m, (hf.rows - 1) * cell_m);
    const Eigen::Vector2d origin = r.Has("origin") ? GetPoint2(r, "origin") : Eigen::Vector2d(-extent / 2);
    hf.origin_x_m = origin.x();
    hf.origin_y_m = origin.y();
    const double full_scale = image.depth() == CV_16U ? 65535.0 : 255.0;
    hf.heights_m.resize(static_cast<std::size_t>(hf.cols) * hf.rows);
    for (int row = 0; row < image.rows; ++row) {
      const int j = hf.rows - 1 - row;  // image top row is the north (+y) edge, so the PNG reads like a map
      for (int i = 0; i < image.cols; ++i) {
        const double v = image.depth() == CV_16U ? image.at<uint16_t>(row, i) : image.at<uint8_t>(row, i);
        hf.heights_m[static_cast<std::size_t>(j) * hf.cols + i] = static_cast<float>(z_min + v / full_scale * (z_max - z_min));
      }
    }
    r.Finish();
  }

  // ---- objects ----
  // Adds primitives to the world for one object, given in the object's frame.
  struct Emitter {
    Loader* loader;
    Eigen::Isometry3d T_world_object;
    bool ground_extension;  // grounded parts reach down to the lowest terrain under them
    int object;

    Shape& Add(ShapeKind kind, const Eigen::Vector3d& center_object, const Eigen::Matrix3d& R_object_shape, int material) {
      Shape s;
      s.kind = kind;
      s.T_world_shape = T_world_object * (Eigen::Translation3d(center_object) * Eigen::Isometry3d(R_object_shape));
      s.material = material;
      s.object = object;
      loader->world_.shapes.push_back(s);
      return loader->world_.shapes.back();
    }
    void Box(const Eigen::Vector3d& center, const Eigen::Vector3d& half, int material,
             const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
      Add(ShapeKind::kBox, center, R, material).half_extents_m = half;
    }
    // How far below the object's base plane the terrain drops under the footprint (<= 0).
    double GroundDrop(const Eigen::Vector2d& center_xy, const Eigen::Vector2d& half_xy) const {
      if (!ground_extension) return 0.0;
      const Heightfield& t = loader->world_.terrain;
      const int n = std::clamp(static_cast<int>(std::ceil(2 * half_xy.maxCoeff() / t.cell_m)) + 1, 2, 40);
      double lowest = std::numeric_limits<double>::infinity();
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          const Eigen::Vector3d p_object(center_xy.x() + half_xy.x() * (2.0 * a / (n - 1) - 1),
                                         center_xy.y() + half_xy.y() * (2.0 * b / (n - 1) - 1), 0.0);
          const Eigen::Vector3d p = T_world_object * p_object;
          lowest = std::min(lowest, t.HeightAt(p.x(), p.y()) - p.z());
        }
      }
      return lowest < 0 ? lowest - 0.05 : 0.0;  // a little deeper so no gap shows at the foot
    }
    // A box standing on the ground with its top at top_z.
    void GroundedBox(const Eigen::Vector2d& center_xy, const Eigen::Vector2d& half_xy, double top_z, int material) {
      const double bottom = GroundDrop(center_xy, half_xy);
      Box({center_xy.x(), center_xy.y(), 0.5 * (top_z + bottom)}, {half_xy.x(), half_xy.y(), 0.5 * (top_z - bottom)}, material);
    }
    void GroundedCylinder(const Eigen::Vector2d& center_xy, double radius, double top_z, int material) {
      const double bottom = GroundDrop(center_xy, {radius, radius});
      Shape& s = Add(ShapeKind::kCylinder, {center_xy.x(), center_xy.y(), 0.5 * (top_z + bottom)},
                     Eigen::Matrix3d::Identity(), material);
      s.radius_m = radius;
      s.half_height_m = 0.5 * (top_z - bottom);
    }
    void Sphere(const Eigen::Vector3d& center, double radius, int material) {
      Add(ShapeKind::kSphere, center, Eigen::Matrix3d::Identity(), material).radius_m = radius;
    }
    // A cylinder or capsule between two points of the object frame (axis from a to b).
    void Round(ShapeKind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int material) {
      const Eigen::Vector3d axis = b - a;
      const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
      Shape& s = Add(kind, 0.5 * (a + b), R, material);
      s.radius_m = radius;
      s.half_height_m = 0.5 * axis.norm();
    }
  };

  Eigen::Vector3d GetSize3(const YamlReader& r, std::string_view key) const {
    const Eigen::VectorXd v = r.GetVector(key, 3);
    if (!(v.minCoeff() >= kMinLengthM && v.maxCoeff() <= kMaxLengthM)) r.Fail(key, "every size must be in [0.001, 10000] m");
    return v;
  }
  Eigen::Vector2d GetSize2(const YamlReader& r, std::string_view key) const {
    const Eigen::VectorXd v = r.GetVector(key, 2);
    if (!(v.minCoeff() >= kMinLengthM && v.maxCoeff() <= kMaxLengthM)) r.Fail(key, "every size must be in [0.001, 10000] m");
    return v;
  }
  int GetCount(const YamlReader& r, std::string_view key, int fallback, int lo, int hi) const {
    const int v = r.Get<int>(key, fallback);
    if (v < lo || v > hi) r.Fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }

  // name_offset: objects already there from an included world, so default names stay unique.
  void ParseObject(const YamlReader& r, int index, int name_offset) {
    if (!r.Has("kind")) r.Get<std::string>("kind");  // throws "required key is missing"
    const std::string kind = r.GetEnum("kind", kObjectKinds, "");
    const std::string name = r.Get<std::string>("name", kind + std::to_string(name_offset + index));
    const bool primitive = kind == "box" || kind == "cylinder" || kind == "sphere" || kind == "capsule";
    if (kind == "wall") {
      BeginObject(kind, name);
      ParseWall(r);
      EndObject();
      CheckObjectExtent(r);
      r.Finish();
      return;
    }
    if (r.Has("xyz") == r.Has("xy")) r.FailHere("give the position as exactly one of 'xyz' or 'xy'");
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    if (r.Has("xyz")) {
      xyz = r.GetVector("xyz", 3);
      if (!(xyz.head<2>().cwiseAbs().maxCoeff() <= kMaxCoordinateM && std::abs(xyz.z()) <= kMaxHeightM))
        r.Fail("xyz", "x and y must be in [-100000, 100000] m and z in [-10000, 10000] m");
    } else {
      xyz.head<2>() = GetPoint2(r, "xy");
    }
    const Eigen::Vector3d rpy_deg = r.OptionalVector("rpy_deg", 3).value_or(Eigen::Vector3d::Zero());
    if (!(rpy_deg.cwiseAbs().maxCoeff() <= 360.0)) r.Fail("rpy_deg", "each angle must be in [-360, 360] degrees");
    const Eigen::Vector3d rpy = rpy_deg * kDegToRad;
    const bool on_ground = r.Get<bool>("on_ground", !primitive);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = RotationFromRpy(rpy);
    T.translation() = xyz;
    if (on_ground) T.translation().z() += world_.terrain.HeightAt(xyz.x(), xyz.y());
    BeginObject(kind, name);
    Emitter e{this, T, on_ground, static_cast<int>(world_.objects.size()) - 1};
    if (primitive) {
      ParsePrimitive(r, kind, &e);
      if (on_ground) {
        // Lift so the lowest point of the shape sits xyz.z above the terrain.
        Shape& s = world_.shapes.back();
        s.T_world_shape.translation().z() += s.T_world_shape.translation().z() - ShapeBounds(s).min().z();
      }
    } else {
      ParseComposite(r, kind, &e);
    }
    EndObject();
    CheckObjectExtent(r);
    r.Finish();
  }

  // The last object must stay within kMaxOutsideTerrainM of the terrain in x and y (and within kMaxHeightM in z):
  // blamed on its size key when it has one (the usual culprit), else on its position.
  void CheckObjectExtent(const YamlReader& r) const {
    const WorldObject& o = world_.objects.back();
    Eigen::AlignedBox3d box;
    for (int k = o.first_shape; k < o.first_shape + o.num_shapes; ++k) box.extend(ShapeBounds(world_.shapes[k]));
    if (box.isEmpty()) return;
    const Heightfield& t = world_.terrain;
    const double m = kMaxOutsideTerrainM;
    const bool inside = box.min().x() >= t.origin_x_m - m && box.max().x() <= t.max_x_m() + m &&
                        box.min().y() >= t.origin_y_m - m && box.max().y() <= t.max_y_m() + m &&
                        box.min().z() >= -kMaxHeightM && box.max().z() <= kMaxHeightM;
    if (inside) return;
    std::string key = "xy";
    for (const char* k : {"size", "length_m", "radius_m", "height_m", "canopy_radius_m", "to", "xyz"}) {
      if (r.Has(k)) {
        key = k;
        break;
      }
    }
    char msg[320];
    std::snprintf(msg, sizeof(msg),
                  "object '%s' spans x [%.6g, %.6g], y [%.6g, %.6g], z [%.6g, %.6g] m: more than %.0f m past the "
                  "terrain (x [%.6g, %.6g], y [%.6g, %.6g]) or beyond 10 km in height",
                  o.name.substr(0, 60).c_str(), box.min().x(), box.max().x(), box.min().y(), box.max().y(), box.min().z(),
                  box.max().z(), m, t.origin_x_m, t.max_x_m(), t.origin_y_m, t.max_y_m());
    r.Fail(key, msg);
  }

  void BeginObject(const std::string& kind, const std::string& name) {
    WorldObject o;
    o.kind = kind;
    o.name = name;
    o.first_shape = static_cast<int>(world_.shapes.size());
    world_.objects.push_back(o);
  }
  void EndObject() {
    WorldObject& o = world_.objects.back();
    o.num_shapes = static_cast<int>(world_.shapes.size()) - o.first_shape;
  }

  void ParsePrimitive(const YamlReader& r, const std::string& kind, Emitter* e) {
    const int material = MaterialIndex(r, "material");
    if (kind == "box") {
      e->Box(Eigen::Vector3d::Zero(), GetSize3(r, "size") / 2, material);
    } else if (kind == "sphere") {
      e->Sphere(Eigen::Vector3d::Zero(), r.GetInRange("radius_m", kMinLengthM, kMaxLengthM), material);
    } else {
      Shape& s = e->Add(kind == "cylinder" ? ShapeKind::kCylinder : ShapeKind::kCapsule, Eigen::Vector3d::Zero(),
                        Eigen::Matrix3d::Identity(), material);
      s.radius_m = r.GetInRange("radius_m", kMinLengthM, kMaxLengthM);
      s.half_height_m = r.GetInRange("height_m", kMinLengthM, kMaxLengthM) / 2;
    }
  }

  void ParseComposite(const YamlReader& r, const std::string& kind, Emitter* e) {
    const int material = MaterialIndex(r, "material");
    if (kind == "tree") {
      TreeParams p;
      p.trunk_radius_m = r.GetInRange("trunk_radius_m", kMinLengthM, kMaxLengthM, p.trunk_radius_m);
      p.trunk_height_m = r.GetInRange("trunk_height_m", kMinLengthM, kMaxLengthM, p.trunk_height_m);
      p.canopy_radius_m = r.GetInRange("canopy_radius_m", kMinLengthM, kMaxLengthM, p.canopy_radius_m);
      p.canopy_spheres = GetCount(r, "canopy_spheres", p.canopy_spheres, 1, 16);
      p.canopy_material = MaterialIndex(r, "canopy_material");
      EmitTree(p, material, e);
    } else if (kind == "pole") {
      const double radius = r.GetInRange("radius_m", kMinLengthM, kMaxLengthM, 0.08);
      const double height = r.GetInRange("height_m", kMinLengthM, kMaxLengthM, 4.0);
      const double head = r.GetInRange("head_radius_m", 0.0, kMaxLengthM, 0.0);
      EmitPole(radius, height, head, material, e);
    } else if (kind == "building") {
      const Eigen::Vector3d size = GetSize3(r, "size");
      double top = size.z();
      e->GroundedBox({0, 0}, size.head<2>() / 2, top, material);
      if (auto u = r.OptionalChild("upper_floor")) {
        const double h = u->GetInRange("height_m", kMinLengthM, kMaxLengthM);
        const double o = u->GetInRange("overhang_m", 0.0, kMaxLengthM, 1.0);
        const int m = MaterialIndex(*u, "material", material);
        u->Finish();
        e->Box({0, 0, top + h / 2}, {size.x() / 2 + o, size.y() / 2 + o, h / 2}, m);
        top += h;
      }
      if (auto eaves = r.OptionalChild("eaves")) {
        const double o = eaves->GetInRange("overhang_m", 0.0, kMaxLengthM, 0.6);
        const double t = eaves->GetInRange("thickness_m", kMinLengthM, kMaxLengthM, 0.2);
        const int m = MaterialIndex(*eaves, "material", material);
        eaves->Finish();
        double half_x = size.x() / 2 + o, half_y = size.y() / 2 + o;
        if (r.Has("upper_floor")) {
          const Shape& upper = world_.shapes.back();
          half_x = upper.half_extents_m.x() + o;
          half_y = upper.half_extents_m.y() + o;
        }
        e->Box({0, 0, top + t / 2}, {half_x, half_y, t / 2}, m);
      }
    } else if (kind == "bridge") {
      const double length = r.GetInRange("length_m", kMinLengthM, kMaxLengthM);
      const double width = r.GetInRange("width_m", kMinLengthM, kMaxLengthM);
      const double thickness = r.GetInRange("deck_thickness_m", kMinLengthM, kMaxLengthM, 0.4);
      const double clearance = r.GetInRange("clearance_m", kMinLengthM, kMaxLengthM);
      const double pillar_r = r.GetInRange("pillar_radius_m", kMinLengthM, kMaxLengthM, 0.3);
      const int per_side = GetCount(r, "pillars_per_side", 2, 2, kMaxRepeat);
      const double railing = r.GetInRange("railing_height_m", 0.0, kMaxLengthM, 0.0);
      const int pillar_material = MaterialIndex(r, "pillar_material", material);
      if (2 * pillar_r >= length || 2 * pillar_r >= width) r.Fail("pillar_radius_m", "pillars do not fit under the deck");
      e->Box({0, 0, clearance + thickness / 2}, {length / 2, width / 2, thickness / 2}, material);
      for (int side = -1; side <= 1; side += 2) {
        for (int k = 0; k < per_side; ++k) {
          const double x = -length / 2 + pillar_r + (length - 2 * pillar_r) * k / (per_side - 1);
          e->GroundedCylinder({x, side * (width / 2 - pillar_r)}, pillar_r, clearance, pillar_material);
        }
        if (railing > 0) {
          e->Box({0, side * (width / 2 - 0.03), clearance + thickness + railing / 2}, {length / 2, 0.03, railing / 2},
                 pillar_material);
        }
      }
    } else if (kind == "ramp") {
      const double length = r.GetInRange("length_m", kMinLengthM, kMaxLengthM);
      const double width = r.GetInRange("width_m", kMinLengthM, kMaxLengthM);
      const double angle = r.GetInRange("angle_deg", 0.1, 45.0, 10.0) * kDegToRad;
      const double thickness = r.GetInRange("thickness_m", kMinLengthM, kMaxLengthM, 0.3);
      const double platform = r.GetInRange("platform_length_m", 0.0, kMaxLengthM, 0.0);
      const double rise = length * std::tan(angle);
      // The top face runs from the ground line at x = 0 to (length, rise); extending it by `bury` below
      // ground makes the foot meet the terrain without a step.
      const double bury = thickness / std::sin(angle) + 0.1;
      const double slope_len = length / std::cos(angle) + bury;
      const Eigen::Vector3d along(std::cos(angle), 0, std::sin(angle));
      const Eigen::Vector3d normal(-std::sin(angle), 0, std::cos(angle));
      const Eigen::Vector3d top_mid = along * (0.5 * slope_len - bury);
      const Eigen::Matrix3d R = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
      e->Box(top_mid - normal * (thickness / 2), {slope_len / 2, width / 2, thickness / 2}, material, R);
      if (platform > 0) e->GroundedBox({length + platform / 2, 0}, {platform / 2, width / 2}, rise, material);
    } else if (kind == "desk") {
      const Eigen::Vector3d size = GetSize3(r, "size");
      const double top_t = r.GetInRange("top_thickness_m", kMinLengthM, kMaxLengthM, 0.04);
      const double leg = r.GetInRange("leg_size_m", kMinLengthM, kMaxLengthM, 0.05);
      if (top_t >= size.z() || 2 * leg >= size.x() || 2 * leg >= size.y()) r.Fail("size", "too small for its top and legs");
      e->Box({0, 0, size.z() - top_t / 2}, {size.x() / 2, size.y() / 2, top_t / 2}, material);
      for (int sx = -1; sx <= 1; sx += 2) {
        for (int sy = -1; sy <= 1; sy += 2) {
          e->GroundedBox({sx * (size.x() / 2 - leg / 2), sy * (size.y() / 2 - leg / 2)}, {leg / 2, leg / 2},
                         size.z() - top_t, material);
        }
      }
    } else if (kind == "shelf") {
      // Open side faces local +x; the back panel is at -x.
      const Eigen::Vector3d size = GetSize3(r, "size");
      const int boards = GetCount(r, "boards", 4, 1, kMaxRepeat);
      const double t = r.GetInRange("board_thickness_m", kMinLengthM, kMaxLengthM, 0.03);
      if (3 * t >= size.x() || 3 * t >= size.y() || (boards + 1) * t >= size.z()) r.Fail("size", "too small for its boards");
      const Eigen::Vector2d half = size.head<2>() / 2;
      e->GroundedBox({0, -half.y() + t / 2}, {half.x(), t / 2}, size.z(), material);
      e->GroundedBox({0, half.y() - t / 2}, {half.x(), t / 2}, size.z(), material);
      e->GroundedBox({-half.x() + t / 2, 0}, {t / 2, half.y() - t}, size.z(), material);
      std::vector<double> board_z;
      for (int k = 0; k < boards; ++k) {
        const double z = 0.05 + (size.z() - 0.05 - t) * k / std::max(1, boards - 1) + t / 2;
        e->Box({t / 2, 0, z}, {half.x() - t / 2, half.y() - t, t / 2}, material);
        board_z.push_back(z);
      }
      // Rows of books / binders standing on the boards (one textured box per row), drawn from the world's
      // seed and the object's index, so every shelf is filled differently.
      std::vector<int> books;
      if (auto list = r.OptionalChild("book_materials")) {
        for (const YamlReader& m : list->Items()) {
          const int index = world_.FindMaterial(m.As<std::string>());
          if (index < 0) m.FailHere("unknown material '" + m.As<std::string>() + "'");
          books.push_back(index);
        }
        if (books.empty()) r.Fail("book_materials", "needs at least one material");
      }
      const double fill = r.GetInRange("book_fill", 0.0, 1.0, 0.85);
      if (!books.empty()) {
        std::mt19937_64 rng(static_cast<uint64_t>(world_.seed) * 7919ull + static_cast<uint64_t>(e->object) * 104729ull);
        const double inner_w = 2 * (half.y() - t), depth = std::min(2 * half.x() - t - 0.02, 0.28);
        for (std::size_t k = 0; k + 1 < board_z.size(); ++k) {
          const double z0 = board_z[k] + t / 2, clear = board_z[k + 1] - t / 2 - z0;
          if (clear < 0.08) continue;
          double y = -inner_w / 2;
          const int rows = 1 + static_cast<int>(Uniform01(rng) * 2.99);
          for (int row = 0; row < rows; ++row) {
            const double w = inner_w * fill / rows * (0.75 + 0.5 * Uniform01(rng));
            const double gap = (inner_w * (1 - fill) / rows) * Uniform01(rng);
            y += gap;
            const double w_fit = std::min(w, inner_w / 2 - y);
            if (w_fit < 0.05) break;
            const double h = clear * (0.72 + 0.22 * Uniform01(rng));
            const int m = books[static_cast<std::size_t>(Uniform01(rng) * books.size()) % books.size()];
            e->Box({half.x() - 0.01 - depth / 2, y + w_fit / 2, z0 + h / 2}, {depth / 2, w_fit / 2, h / 2}, m);
            y += w_fit;
          }
        }
      }
    } else if (kind == "cabinet") {
      // Doors face local +x.
      const Eigen::Vector3d size = GetSize3(r, "size");
      const int door_material = MaterialIndex(r, "door_material", material);
      e->GroundedBox({-0.01, 0}, {size.x() / 2 - 0.01, size.y() / 2}, size.z(), material);
      e->Box({size.x() / 2 - 0.01, 0, size.z() / 2 + 0.02}, {0.01, size.y() / 2 - 0.01, size.z() / 2 - 0.04}, door_material);
    } else if (kind == "poster") {
      // Base = bottom centre of the poster; its face looks along local +x.
      const Eigen::Vector2d size = GetSize2(r, "size");
      const double t = r.GetInRange("thickness_m", kMinLengthM, kMaxLengthM, 0.005);
      e->Box({t / 2, 0, size.y() / 2}, {t / 2, size.x() / 2, size.y() / 2}, material);
    } else {
      ParseFurniture(r, kind, material, e);
    }
  }

  // An office chair: five-star base (a flat disc), gas post, seat and back; the sitter faces local +x.
  void EmitChair(const Eigen::Vector3d& at, double yaw, int fabric, int frame, Emitter* e) {
    const Eigen::Matrix3d R = RotationFromRpy({0, 0, yaw});
    auto p = [&](double x, double y, double z) { return Eigen::Vector3d(at + R * Eigen::Vector3d(x, y, z)); };
    e->Round(ShapeKind::kCylinder, p(0, 0, 0.0), p(0, 0, 0.05), 0.3, frame);
    e->Round(ShapeKind::kCylinder, p(0, 0, 0.05), p(0, 0, 0.4), 0.03, frame);
    e->Box(p(0, 0, 0.44), {0.23, 0.23, 0.04}, fabric, R);
    e->Box(p(-0.22, 0, 0.75), {0.03, 0.21, 0.25}, fabric, R);
    e->Box(p(-0.2, 0, 0.5), {0.02, 0.03, 0.08}, frame, R);
  }

  // Office furniture and fittings built from boxes, cylinders, spheres and capsules (docs/formats.md lists each
  // kind's keys). Local frame: x is the front (the side a user faces or uses), z up, base on the ground.
  void ParseFurniture(const YamlReader& r, const std::string& kind, int material, Emitter* e) {
    if (kind == "workstation") {
      // A desk (local x across its width, the user on the -y side looking +y), monitors at the back, a
      // keyboard and mouse in front of them, an optional drawer pedestal and an optional chair.
      const Eigen::Vector3d size = GetSize3(r, "size");
      const int frame = MaterialIndex(r, "frame_material", material);
      const int screen = MaterialIndex(r, "screen_material", frame);
      const int keys = MaterialIndex(r, "keyboard_material", frame);
      const int chair = MaterialIndex(r, "chair_material", -1);
      const int monitors = GetCount(r, "monitors", 1, 0, 3);
      const bool pedestal = r.Get<bool>("pedestal", false);
      const double chair_yaw = r.GetInRange("chair_yaw_deg", -360.0, 360.0, 0.0) * kDegToRad;
      const double chair_x = r.GetInRange("chair_offset_m", -10.0, 10.0, 0.0);
      const double top_t = 0.03, leg = 0.05;
      if (size.x() < 0.6 || size.y() < 0.5 || size.z() < 0.4) r.Fail("size", "a workstation desk needs at least 0.6 x 0.5 x 0.4 m");
      const Eigen::Vector2d half = size.head<2>() / 2;
      e->Box({0, 0, size.z() - top_t / 2}, {half.x(), half.y(), top_t / 2}, material);
      for (int sx = -1; sx <= 1; sx += 2) {
        for (int sy = -1; sy <= 1; sy += 2) {
          e->GroundedBox({sx * (half.x() - leg / 2), sy * (half.y() - leg / 2)}, {leg / 2, leg / 2}, size.z() - top_t, material);
        }
      }
      e->Box({0, half.y() - 0.02, size.z() * 0.6}, {half.x() - leg, 0.01, size.z() * 0.25}, material);  // modesty panel
      if (pedestal) e->GroundedBox({half.x() - leg - 0.22, 0.05}, {0.2, half.y() - 0.12}, size.z() - top_t - 0.05, frame);
      const double top = size.z();
      for (int m = 0; m < monitors; ++m) {
        const double x = (m - 0.5 * (monitors - 1)) * 0.58;
        const double y = half.y() - 0.18;
        e->Box({x, y + 0.03, top + 0.01}, {0.12, 0.09, 0.01}, frame);
        e->Box({x, y + 0.05, top + 0.15}, {0.03, 0.015, 0.14}, frame);
        e->Box({x, y + 0.02, top + 0.34}, {0.28, 0.02, 0.17}, frame);
        e->Box({x, y - 0.001, top + 0.345}, {0.26, 0.002, 0.15}, screen,
               RotationFromRpy({0, 0, kPi}));  // the picture reads correctly seen from the user
      }
      if (monitors > 0) {
        e->Box({0, half.y() - 0.45, top + 0.012}, {0.22, 0.075, 0.012}, keys);
        e->Box({0.33, half.y() - 0.45, top + 0.015}, {0.03, 0.05, 0.015}, frame);
      }
      if (chair >= 0) EmitChair({chair_x, -half.y() + 0.05, 0}, kPi / 2 + chair_yaw, chair, frame, e);
    } else if (kind == "chair") {
      EmitChair({0, 0, 0}, 0.0, material, MaterialIndex(r, "frame_material", material), e);
    } else if (kind == "plant") {
      // A pot with soil and a bushy top of a few foliage spheres.
      const double h = r.GetInRange("height_m", kMinLengthM, kMaxLengthM, 1.2);
      const double pot_r = r.GetInRange("pot_radius_m", kMinLengthM, kMaxLengthM, 0.2);
      const int foliage = MaterialIndex(r, "foliage_material");
      if (h < 3 * pot_r) r.Fail("height_m", "must be at least 3 pot radii");
      const double pot_h = std::min(0.45, 0.3 * h);
      e->GroundedCylinder({0, 0}, pot_r, pot_h, material);
      e->Round(ShapeKind::kCylinder, {0, 0, pot_h}, {0, 0, h - 1.2 * pot_r}, 0.015, foliage);
      const double fr = 1.3 * pot_r;
      e->Sphere({0, 0, h - fr}, fr, foliage);
      for (int k = 0; k < 3; ++k) {
        const double a = 2 * kPi * k / 3 + 0.4;
        e->Sphere({0.7 * fr * std::cos(a), 0.7 * fr * std::sin(a), h - 1.7 * fr}, 0.75 * fr, foliage);
      }
    } else if (kind == "coat_stand") {
      const double h = r.GetInRange("height_m", kMinLengthM, kMaxLengthM, 1.8);
      const int coat = MaterialIndex(r, "coat_material", -1);
      e->Round(ShapeKind::kCylinder, {0, 0, 0}, {0, 0, 0.03}, 0.25, material);
      e->Round(ShapeKind::kCylinder, {0, 0, 0.03}, {0, 0, h}, 0.02, material);
      e->Sphere({0, 0, h}, 0.035, material);
      for (int k = 0; k < 4; ++k) {
        const double a = kPi / 2 * k;
        e->Round(ShapeKind::kCapsule, {0, 0, h - 0.1}, {0.16 * std::cos(a), 0.16 * std::sin(a), h - 0.02}, 0.012, material);
      }
      if (coat >= 0) {
        e->Box({0.16, 0, h - 0.45}, {0.06, 0.2, 0.36}, coat);
        e->Sphere({0, -0.17, h - 0.15}, 0.1, coat);  // a hat... or a scarf bundle
      }
    } else if (kind == "printer") {
      const Eigen::Vector3d size = GetSize3(r, "size");
      const int panel = MaterialIndex(r, "panel_material", material);
      e->GroundedBox({0, 0}, size.head<2>() / 2, size.z() * 0.85, material);
      e->Box({-0.05 * size.x(), 0, size.z() * 0.925}, {size.x() * 0.45, size.y() * 0.48, size.z() * 0.075}, panel);
      e->Box({size.x() * 0.5 + 0.015, 0, size.z() * 0.55}, {0.015, size.y() * 0.4, size.z() * 0.03}, panel);  // tray
      e->Box({size.x() * 0.5 + 0.003, size.y() * 0.3, size.z() * 0.8}, {0.004, size.y() * 0.12, size.z() * 0.04}, panel);
    } else if (kind == "fire_extinguisher") {
      const double h = r.GetInRange("height_m", kMinLengthM, kMaxLengthM, 0.6);
      const double rad = r.GetInRange("radius_m", kMinLengthM, kMaxLengthM, 0.08);
      const int detail = MaterialIndex(r, "detail_material", material);
      e->GroundedCylinder({0, 0}, rad, h - rad, material);
      e->Sphere({0, 0, h - rad}, rad, material);
      e->Box({0, 0, h + 0.02}, {0.03, 0.05, 0.03}, detail);
      e->Round(ShapeKind::kCylinder, {0.0, 0.05, h + 0.02}, {0.0, rad + 0.05, 0.3 * h}, 0.012, detail);
      e->Box({-rad - 0.01, 0, 0.55 * h}, {0.01, 0.7 * rad, 0.04}, detail);  // wall bracket band
    } else if (kind == "whiteboard") {
      // Base = bottom centre on the wall, the board facing local +x.
      const Eigen::Vector2d size = GetSize2(r, "size");
      const int board = MaterialIndex(r, "board_material");
      const double f = 0.025;
      e->Box({0.01, 0, size.y() / 2}, {0.01, size.x() / 2 - f, size.y() / 2 - f}, board);
      for (int side = -1; side <= 1; side += 2) {
        e->Box({0.015, side * (size.x() / 2 - f / 2), size.y() / 2}, {0.015, f / 2, size.y() / 2}, material);
        e->Box({0.015, 0, size.y() / 2 + side * (size.y() / 2 - f / 2)}, {0.015, size.x() / 2 - f, f / 2}, material);
      }
      e->Box({0.05, 0, -0.01}, {0.04, size.x() * 0.35, 0.01}, material);  // marker tray
    } else if (kind == "person") {
      // A standing person facing local +x: legs, hips, torso, arms, neck and head, scaled to height_m.
      const double h = r.GetInRange("height_m", kMinLengthM, kMaxLengthM, 1.75);
      const int legs = MaterialIndex(r, "legs_material", material);
      const int skin = MaterialIndex(r, "skin_material", material);
      const double s = h / 1.75;
      const double arm_swing = r.GetInRange("arm_swing_deg", -90.0, 90.0, 0.0) * kDegToRad;
      for (int side = -1; side <= 1; side += 2) {
        e->Round(ShapeKind::kCapsule, {0.0, side * 0.1 * s, 0.07 * s}, {0.0, side * 0.1 * s, 0.85 * s}, 0.07 * s, legs);
        const Eigen::Vector3d shoulder(0.0, side * 0.23 * s, 1.4 * s);
        const Eigen::Vector3d hand = shoulder + Eigen::Vector3d(side * std::sin(arm_swing) * 0.6 * s, 0.02 * side * s, -0.6 * s * std::cos(arm_swing));
        e->Round(ShapeKind::kCapsule, shoulder, hand, 0.05 * s, material);
      }
      e->Box({0, 0, 0.95 * s}, {0.11 * s, 0.18 * s, 0.1 * s}, legs);
      e->Round(ShapeKind::kCapsule, {0, 0, 1.05 * s}, {0, 0, 1.38 * s}, 0.17 * s, material);
      e->Round(ShapeKind::kCylinder, {0, 0, 1.5 * s}, {0, 0, 1.58 * s}, 0.05 * s, skin);
      e->Sphere({0, 0, 1.65 * s}, 0.1 * s, skin);
    } else if (kind == "ceiling_light") {
      // Base = the centre of the fitting's top, against the ceiling; a housing with a light panel underneath
      // and a lamp (a light source for the camera) just below it. state: on, dimmed (30 %) or off.
      const Eigen::Vector2d size = GetSize2(r, "size");
      const int panel = MaterialIndex(r, "panel_material");
      const std::string state = r.GetEnum("state", {"on", "dimmed", "off"}, "on");
      const double intensity = r.GetInRange("intensity", 0.0, 100.0, 3.0);
      const Eigen::Vector3d color = GetColor(r, "color", Eigen::Vector3d(1.0, 0.96, 0.9));
      const double range = r.GetInRange("range_m", kMinLengthM, kMaxLengthM, 8.0);
      const double level = state == "on" ? 1.0 : state == "dimmed" ? 0.3 : 0.0;
      e->Box({0, 0, -0.03}, {size.x() / 2, size.y() / 2, 0.03}, material);
      e->Box({0, 0, -0.065}, {size.x() / 2 - 0.03, size.y() / 2 - 0.03, 0.005}, PanelMaterial(panel, level));
      Lamp lamp;
      lamp.name = world_.objects.back().name;
      lamp.position_m = e->T_world_object * Eigen::Vector3d(0, 0, -0.1);
      lamp.direction = e->T_world_object.linear() * Eigen::Vector3d(0, 0, -1);
      lamp.color = color * (intensity * level);
      lamp.range_m = range;
      lamp.spread = 0.6;
      if (r.Has("room")) {
        const Eigen::VectorXd v = r.GetVector("room", 4);
        if (!(v[2] > v[0] && v[3] > v[1])) r.Fail("room", "expected [xmin, ymin, xmax, ymax] with max > min");
        lamp.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(v[0], v[1], -1e3), Eigen::Vector3d(v[2], v[3], 1e3));
      }
      if (level > 0) world_.lighting.lamps.push_back(lamp);
    }
  }

  // The panel material as seen at a lamp level: its own for 1, otherwise a copy with the emission scaled
  // (named "<panel>@<percent>"), made once.
  int PanelMaterial(int panel, double level) {
    if (level >= 1.0) return panel;
    const std::string name = world_.materials[panel].name + "@" + std::to_string(static_cast<int>(std::lround(level * 100)));
    const int existing = world_.FindMaterial(name);
    if (existing >= 0) return existing;
    Material m = world_.materials[panel];
    m.name = name;
    m.emissive_rgb *= level;
    world_.materials.push_back(m);
    return static_cast<int>(world_.materials.size()) - 1;
  }

  struct TreeParams {
    double trunk_radius_m = 0.2;
    double trunk_height_m = 2.5;  // clear height under the canopy
    double canopy_radius_m = 2.0;
    int canopy_spheres = 1;
    int canopy_material = 0;
  };

  void EmitTree(const TreeParams& p, int trunk_material, Emitter* e) {
    const double r = p.canopy_radius_m;
    e->GroundedCylinder({0, 0}, p.trunk_radius_m, p.trunk_height_m + 0.5 * r, trunk_material);
    e->Sphere({0, 0, p.trunk_height_m + r}, r, p.canopy_material);
    for (int k = 1; k < p.canopy_spheres; ++k) {
      const double a = 2 * kPi * (k - 1) / (p.canopy_spheres - 1);
      e->Sphere({0.6 * r * std::cos(a), 0.6 * r * std::sin(a), p.trunk_height_m + 1.1 * r}, 0.65 * r, p.canopy_material);
    }
  }

  void EmitPole(double radius, double height, double head, int material, Emitter* e) {
    e->GroundedCylinder({0, 0}, radius, height, material);
    if (head > 0) e->Sphere({0, 0, height}, head, material);
  }

  void ParseWall(const YamlReader& r) {
    const Eigen::Vector2d from = GetPoint2(r, "from"), to = GetPoint2(r, "to");
    const double length = (to - from).norm();
    if (length < 1e-6) r.Fail("to", "wall has zero length");
    const double height = r.GetInRange("height_m", kMinLengthM, kMaxLengthM);
    const double thickness = r.GetInRange("thickness_m", kMinLengthM, kMaxLengthM, 0.2);
    const int material = MaterialIndex(r, "material");
    const bool on_ground = r.Get<bool>("on_ground", true);
    const double z = r.GetInRange("z", -kMaxHeightM, kMaxHeightM, 0.0);
    // Openings along the wall, as [start, end] distances from `from`: doors (from the floor, a lintel above
    // when height_m > 0) and windows (wall below the sill and above the top, a frame and a pane in between).
    struct Opening {
      double start = 0, end = 0;
      double bottom = 0;  // wall up to here (a window's sill)
      double top = 0;     // wall from here up (0: none)
      int frame_material = -1;
      int pane_material = -1;
      int mullions = 0;
      bool window = false;
      const YamlReader* item = nullptr;
    };
    std::vector<Opening> openings;
    std::vector<YamlReader> items;
    if (auto doors = r.OptionalChild("doors")) {
      for (const YamlReader& d : doors->Items()) items.push_back(d);
    }
    const std::size_t n_doors = items.size();
    if (auto windows = r.OptionalChild("windows")) {
      for (const YamlReader& w : windows->Items()) items.push_back(w);
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      const YamlReader& d = items[i];
      Opening o;
      o.item = &items[i];
      o.window = i >= n_doors;
      const double at = d.GetInRange("at_m", 0.0, kMaxLengthM);
      const double w = d.GetInRange("width_m", kMinLengthM, kMaxLengthM);
      if (at - w / 2 < 0 || at + w / 2 > length) d.Fail("at_m", std::string(o.window ? "window" : "door") + " does not fit inside the wall");
      o.start = at - w / 2;
      o.end = at + w / 2;
      o.frame_material = MaterialIndex(d, "frame_material", -1);
      if (!o.window) {
        const double h = d.GetInRange("height_m", 0.0, kMaxLengthM, 0.0);
        if (h >= height) d.Fail("height_m", "door must be lower than the wall");
        o.top = h;
        if (o.frame_material >= 0 && h <= 0) d.Fail("frame_material", "a door frame needs the door's height_m");
      } else {
        o.bottom = d.GetInRange("sill_m", 0.0, kMaxLengthM, 0.9);
        o.top = d.GetInRange("top_m", kMinLengthM, kMaxLengthM, 2.1);
        if (!(o.top > o.bottom + 0.1)) d.Fail("top_m", "must be at least 0.1 m above sill_m");
        if (o.top >= height) d.Fail("top_m", "window must end below the top of the wall");
        o.pane_material = MaterialIndex(d, "pane_material", -1);
        o.mullions = GetCount(d, "mullions", 1, 0, 20);
      }
      d.Finish();
      openings.push_back(o);
    }
    // Skirting boards along both faces of the solid wall (not across doorways).
    int skirting_material = -1;
    double skirting_h = 0.08, skirting_t = 0.015;
    if (auto sk = r.OptionalChild("skirting")) {
      skirting_material = MaterialIndex(*sk, "material");
      skirting_h = sk->GetInRange("height_m", kMinLengthM, kMaxLengthM, skirting_h);
      skirting_t = sk->GetInRange("thickness_m", kMinLengthM, kMaxLengthM, skirting_t);
      if (skirting_h >= height) sk->Fail("height_m", "must be lower than the wall");
      sk->Finish();
    }
    std::sort(openings.begin(), openings.end(), [](const Opening& a, const Opening& b) { return a.start < b.start; });
    const Eigen::Vector2d mid = 0.5 * (from + to);
    const double yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = RotationFromRpy({0, 0, yaw});
    T.translation() = Eigen::Vector3d(mid.x(), mid.y(), z + (on_ground ? world_.terrain.HeightAt(mid.x(), mid.y()) : 0.0));
    Emitter e{this, T, on_ground, static_cast<int>(world_.objects.size()) - 1};
    const double half_t = thickness / 2;
    auto skirting = [&](double a, double b) {
      if (skirting_material < 0 || b - a < 1e-6) return;
      for (int side = -1; side <= 1; side += 2) {
        e.Box({0.5 * (a + b) - length / 2, side * (half_t + skirting_t / 2), skirting_h / 2},
              {0.5 * (b - a), skirting_t / 2, skirting_h / 2}, skirting_material);
      }
    };
    double start = 0.0;
    auto segment = [&](double a, double b) {
      if (b - a > 1e-6) {
        e.GroundedBox({0.5 * (a + b) - length / 2, 0}, {0.5 * (b - a), half_t}, height, material);
        skirting(a, b);
      }
    };
    for (const Opening& o : openings) {
      if (o.start < start - 1e-9) o.item->Fail("at_m", "openings (doors, windows) overlap");
      segment(start, o.start);
      const double cx = 0.5 * (o.start + o.end) - length / 2, half_w = 0.5 * (o.end - o.start);
      if (o.bottom > 0) {  // wall under the sill
        e.GroundedBox({cx, 0}, {half_w, half_t}, o.bottom, material);
        skirting(o.start, o.end);
      }
      if (o.top > 0) {  // lintel
        const double h = height - o.top;
        e.Box({cx, 0, o.top + h / 2}, {half_w, half_t, h / 2}, material);
      }
      if (o.frame_material >= 0) {
        // Jambs and head trim standing 2 cm proud of both faces; a window also gets a sill board inside.
        const double fw = 0.05, fd = half_t + 0.02;
        const double z0 = o.bottom, z1 = o.top;
        for (int side = -1; side <= 1; side += 2) {
          e.Box({cx + side * (half_w - fw / 2), 0, 0.5 * (z0 + z1)}, {fw / 2, fd, 0.5 * (z1 - z0)}, o.frame_material);
        }
        e.Box({cx, 0, z1 - fw / 2}, {half_w - fw, fd, fw / 2}, o.frame_material);
        if (o.window) {
          e.Box({cx, 0, z0 + fw / 2}, {half_w - fw, fd, fw / 2}, o.frame_material);
          for (int side = -1; side <= 1; side += 2) {
            e.Box({cx, side * (half_t + 0.06), z0 - 0.015}, {half_w + 0.05, 0.08, 0.015}, o.frame_material);
          }
          for (int k = 1; k <= o.mullions; ++k) {
            const double x = o.start + (o.end - o.start) * k / (o.mullions + 1) - length / 2;
            e.Box({x, 0, 0.5 * (z0 + z1)}, {0.025, 0.04, 0.5 * (z1 - z0) - fw}, o.frame_material);
          }
        }
      }
      if (o.window && o.pane_material >= 0) {
        e.Box({cx, 0, 0.5 * (o.bottom + o.top)}, {half_w - 0.01, 0.006, 0.5 * (o.top - o.bottom) - 0.01}, o.pane_material);
      }
      start = o.end;
    }
    segment(start, length);
  }

  // ---- people (walking; not shapes: see WalkingPerson) ----
  void ParsePeople(const YamlReader& list) {
    if (!list.IsSequence()) list.FailHere("expected a list of people ({path: NAME, material: M} or {waypoints: [[x, y], ...], ...})");
    constexpr std::size_t kMaxPeople = 256;  // every laser beam tests each person's bounding box
    for (const YamlReader& r : list.Items()) {
      if (world_.people.size() >= kMaxPeople) r.FailHere("more than " + std::to_string(kMaxPeople) + " people");
      WalkingPerson p;
      p.name = r.Get<std::string>("name", "person_" + std::to_string(world_.people.size()));
      for (const WalkingPerson& other : world_.people) {
        if (other.name == p.name) r.Fail("name", "duplicate person '" + p.name + "'");
      }
      if (r.Has("path") == r.Has("waypoints")) r.FailHere("give the route as exactly one of 'path' or 'waypoints'");
      std::string route_key = "waypoints";
      if (r.Has("path")) {
        route_key = "path";
        const std::string name = r.Get<std::string>("path");
        const WorldPath* path = world_.FindPath(name);
        if (!path) r.Fail("path", "unknown path '" + name + "'");
        if (r.Has("closed")) r.Fail("closed", "a path route is as closed as its path; 'closed' goes with 'waypoints'");
        p.route_m = path->points_m;
        p.closed = path->closed;
      } else {
        p.route_m = GetPoints2(r, "waypoints", 2);
        p.closed = r.Get<bool>("closed", false);
        if (p.closed && p.route_m.size() < 3) r.Fail("closed", "a closed route needs at least 3 waypoints");
      }
      const double offset = r.GetInRange("lateral_offset_m", -10.0, 10.0, 0.0);
      p.route_m = OffsetRoute(p.route_m, p.closed, offset);
      if (p.route_m.size() < 2 || RouteLengthM(p) < 0.1) r.Fail(route_key, "the route must be at least 0.1 m long");
      const Heightfield& t = world_.terrain;
      for (const Eigen::Vector2d& q : p.route_m) {
        if (!(q.x() >= t.origin_x_m && q.x() <= t.max_x_m() && q.y() >= t.origin_y_m && q.y() <= t.max_y_m())) {
          char msg[200];
          std::snprintf(msg, sizeof(msg), "route point (%.6g, %.6g) is off the terrain (x [%.6g, %.6g], y [%.6g, %.6g]): people walk on it",
                        q.x(), q.y(), t.origin_x_m, t.max_x_m(), t.origin_y_m, t.max_y_m());
          r.Fail(route_key, msg);
        }
      }
      const std::string mode = r.GetEnum("mode", {"loop", "ping_pong"}, p.closed ? "loop" : "ping_pong");
      p.mode = mode == "loop" ? WalkingPerson::Mode::kLoop : WalkingPerson::Mode::kPingPong;
      if (p.mode == WalkingPerson::Mode::kLoop && !p.closed)
        r.Fail("mode", "an open route cannot loop: use ping_pong, or a closed route");
      p.speed_mps = r.GetInRange("speed_mps", -3.0, 3.0, p.speed_mps);
      p.start_offset_m = r.GetInRange("start_offset_m", 0.0, kMaxCoordinateM, 0.0);
      p.height_m = r.GetInRange("height_m", 0.5, 2.5, p.height_m);
      p.stride_m = r.GetInRange("stride_m", 0.2, 2.0, p.stride_m);
      p.leg_swing_rad = r.GetInRange("leg_swing_deg", 0.0, 60.0, 20.0) * kDegToRad;
      p.arm_swing_rad = r.GetInRange("arm_swing_deg", 0.0, 60.0, 17.0) * kDegToRad;
      const int material = MaterialIndex(r, "material");
      p.body = PersonBody(p.height_m, material, MaterialIndex(r, "legs_material", material),
                          MaterialIndex(r, "skin_material", material));
      r.Finish();
      world_.people.push_back(std::move(p));
    }
  }

  // ---- scatter ----
  void ParseScatter(const YamlReader& r, int index) {
    if (!r.Has("template")) r.Get<std::string>("template");  // throws "required key is missing"
    const std::string templ = r.GetEnum("template", {"tree", "pole"}, "");
    const int count = GetCount(r, "count", 0, 0, kMaxScatterCount);
    const uint64_t seed = r.Get<uint64_t>("seed", static_cast<uint64_t>(world_.seed) * 1000003ull + index);
    const double spacing = r.GetInRange("min_spacing_m", 0.0, kMaxLengthM, 0.0);
    const double path_clearance = r.GetInRange("path_clearance_m", 0.0, kMaxLengthM, 1.0);
    const double object_clearance = r.GetInRange("object_clearance_m", 0.0, kMaxLengthM, 1.0);
    const int material = MaterialIndex(r, "material");
    // Region: a rectangle [xmin, ymin, xmax, ymax] or a polygon.
    const YamlReader region = r.Child("region");
    std::vector<Eigen::Vector2d> polygon;
    Eigen::AlignedBox2d box;
    if (region.Has("rectangle") == region.Has("polygon")) region.FailHere("region needs exactly one of 'rectangle' or 'polygon'");
    if (region.Has("rectangle")) {
      const Eigen::VectorXd v = region.GetVector("rectangle", 4);
      if (!(v[2] > v[0] && v[3] > v[1])) region.Fail("rectangle", "expected [xmin, ymin, xmax, ymax] with max > min");
      box = Eigen::AlignedBox2d(Eigen::Vector2d(v[0], v[1]), Eigen::Vector2d(v[2], v[3]));
    } else {
      polygon = GetPoints2(region, "polygon", 3);
      for (const auto& p : polygon) box.extend(p);
    }
    region.Finish();
    TreeParams tree;
    Range trunk_r{0.15, 0.3}, trunk_h{2.3, 3.5}, canopy_r{1.5, 3.0}, pole_r{0.06, 0.1}, pole_h{3.0, 5.0}, head_r{0, 0};
    if (templ == "tree") {
      trunk_r = GetPositiveRange(r, "trunk_radius_m", trunk_r);
      trunk_h = GetPositiveRange(r, "trunk_height_m", trunk_h);
      canopy_r = GetPositiveRange(r, "canopy_radius_m", canopy_r);
      tree.canopy_spheres = GetCount(r, "canopy_spheres", 1, 1, 16);
      tree.canopy_material = MaterialIndex(r, "canopy_material");
    } else {
      pole_r = GetPositiveRange(r, "radius_m", pole_r);
      pole_h = GetPositiveRange(r, "height_m", pole_h);
      if (r.Has("head_radius_m")) head_r = GetPositiveRange(r, "head_radius_m", head_r);
    }
    r.Finish();

    // Ground-level obstacles present before this scatter (canopies, decks and eaves are high up).
    std::vector<Eigen::AlignedBox2d> obstacles;
    for (const Shape& s : world_.shapes) {
      const Eigen::AlignedBox3d b = ShapeBounds(s);
      const Eigen::Vector3d c = b.center();
      if (b.min().z() < world_.terrain.HeightAt(c.x(), c.y()) + 2.0) {
        obstacles.emplace_back(b.min().head<2>(), b.max().head<2>());
      }
    }
    // Buckets over the region so each attempt checks only nearby trunks and obstacles (large counts stay fast).
    const double max_radius = templ == "tree" ? trunk_r.hi : pole_r.hi;
    const double bucket = std::max({spacing, 2.0, std::sqrt(box.volume() / std::max(1, count))});
    const Eigen::Vector2d b0 = box.min();
    const int bnx = std::min(2048, static_cast<int>(std::ceil(box.sizes().x() / bucket)) + 1);
    const int bny = std::min(2048, static_cast<int>(std::ceil(box.sizes().y() / bucket)) + 1);
    auto bucket_index = [&](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / bucket)), 0, n - 1);
    };
    std::vector<std::vector<Eigen::Vector2d>> placed_in(static_cast<std::size_t>(bnx) * bny);
    std::vector<std::vector<int>> obstacles_in(static_cast<std::size_t>(bnx) * bny);
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const double grow = object_clearance + max_radius;
      const Eigen::AlignedBox2d& ob = obstacles[k];
      if (ob.exteriorDistance(box.center()) > box.diagonal().norm() / 2 + grow) continue;
      for (int by = bucket_index(ob.min().y() - grow, b0.y(), bny); by <= bucket_index(ob.max().y() + grow, b0.y(), bny); ++by)
        for (int bx = bucket_index(ob.min().x() - grow, b0.x(), bnx); bx <= bucket_index(ob.max().x() + grow, b0.x(), bnx); ++bx)
          obstacles_in[static_cast<std::size_t>(by) * bnx + bx].push_back(static_cast<int>(k));
    }
    std::mt19937_64 rng(seed);
    int placed_count = 0;
    const long max_attempts = 200L * std::max(1, count) + 10000;
    long attempts = 0;
    while (placed_count < count) {
      if (++attempts > max_attempts) {
        r.Fail("count", "could place only " + std::to_string(placed_count) + " of " + std::to_string(count) +
                            " objects in the region with the given spacing and clearances");
      }
      const Eigen::Vector2d p(Draw(rng, {box.min().x(), box.max().x()}), Draw(rng, {box.min().y(), box.max().y()}));
      const double radius = Draw(rng, templ == "tree" ? trunk_r : pole_r);
      const double yaw = Draw(rng, {0, 2 * kPi});
      const double size_u = Uniform01(rng), size_v = Uniform01(rng), size_w = Uniform01(rng);
      if (!polygon.empty() && !InsidePolygon(polygon, p)) continue;
      const int bx = bucket_index(p.x(), b0.x(), bnx), by = bucket_index(p.y(), b0.y(), bny);
      bool ok = true;
      for (int y = std::max(0, by - 1); ok && y <= std::min(bny - 1, by + 1); ++y)
        for (int x = std::max(0, bx - 1); ok && x <= std::min(bnx - 1, bx + 1); ++x)
          for (const Eigen::Vector2d& q : placed_in[static_cast<std::size_t>(y) * bnx + x]) ok = ok && (p - q).norm() >= spacing;
      for (int k : obstacles_in[static_cast<std::size_t>(by) * bnx + bx]) {
        ok = ok && obstacles[k].exteriorDistance(p) - radius >= object_clearance;
      }
      for (const WorldPath& path : world_.paths) ok = ok && path.DistanceM(p) - path.width_m / 2 - radius >= path_clearance;
      if (!ok) continue;
      placed_in[static_cast<std::size_t>(by) * bnx + bx].push_back(p);
      const int k = placed_count++;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = RotationFromRpy({0, 0, yaw});
      T.translation() = Eigen::Vector3d(p.x(), p.y(), world_.terrain.HeightAt(p.x(), p.y()));
      BeginObject(templ, templ + "_s" + std::to_string(index) + "_" + std::to_string(k));
      Emitter e{this, T, true, static_cast<int>(world_.objects.size()) - 1};
      if (templ == "tree") {
        TreeParams t = tree;
        t.trunk_radius_m = radius;
        t.trunk_height_m = trunk_h.lo + (trunk_h.hi - trunk_h.lo) * size_u;
        t.canopy_radius_m = canopy_r.lo + (canopy_r.hi - canopy_r.lo) * size_v;
        EmitTree(t, material, &e);
      } else {
        EmitPole(radius, pole_h.lo + (pole_h.hi - pole_h.lo) * size_u, head_r.lo + (head_r.hi - head_r.lo) * size_w,
                 material, &e);
      }
      EndObject();
    }
  }

  static bool InsidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
          p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x()) {
        inside = !inside;
      }
    }
    return inside;
  }

  const YamlReader& root_;
  std::vector<std::filesystem::path>* chain_;
  WorldDescription world_;
  bool user_default_ = false;
  bool included_ = false;  // world_ started as an included world
};

WorldDescription LoadWorldFile(const std::filesystem::path& file, std::vector<std::filesystem::path>& chain) {
  const YamlReader root = YamlReader::LoadFile(file);
  std::error_code ec;
  chain.push_back(std::filesystem::weakly_canonical(file, ec));
  WorldDescription world = Loader(root, &chain).Load();
  chain.pop_back();
  world.source = file;
  // This file first, then what it includes (the included world's own list).
  world.source_files.insert(world.source_files.begin(), file);
  return world;
}

}  // namespace

WorldDescription LoadWorld(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> chain;
  return LoadWorldFile(file, chain);
}

WorldDescription LoadWorldFromString(const std::string& yaml, const std::string& name) {
  const YamlReader root = YamlReader::LoadString(yaml, name);
  std::vector<std::filesystem::path> chain;
  return Loader(root, &chain).Load();
}

std::vector<std::filesystem::path> WorldSourceFiles(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> files, chain;
  std::filesystem::path current = file;
  for (;;) {
    const YamlReader root = YamlReader::LoadFile(current);
    std::error_code ec;
    chain.push_back(std::filesystem::weakly_canonical(current, ec));
    files.push_back(current);
    if (!root.Has("include")) return files;
    current = ResolveInclude(root, chain);
  }
}

void ApplyLighting(Lighting& l, const YamlReader& r) {
  if (r.Has("time_of_day_h")) {
    // Daylight by the clock: the sun at the equinox at `latitude_deg` (north +), world x east and y north. Its
    // colour warms from white towards orange as it sinks below ~30 degrees.
    if (r.Has("sun_direction")) r.Fail("time_of_day_h", "give either sun_direction or time_of_day_h, not both");
    const double t = r.GetInRange("time_of_day_h", 6.5, 17.5, 12.0);
    const double lat = r.GetInRange("latitude_deg", -80.0, 80.0, 48.0) * kDegToRad;
    const double h = (t - 12.0) * 15.0 * kDegToRad;
    const Eigen::Vector3d to_sun(-std::sin(h), -std::sin(lat) * std::cos(h), std::cos(lat) * std::cos(h));
    l.sun_direction = -to_sun.normalized();
    const double s = std::clamp(to_sun.normalized().z() / 0.5, 0.0, 1.0);
    const double w = s * s * (3 - 2 * s);
    l.sun_color = Eigen::Vector3d(1.0, 0.55, 0.3) + w * (Eigen::Vector3d(1.0, 0.96, 0.9) - Eigen::Vector3d(1.0, 0.55, 0.3));
  } else if (r.Has("latitude_deg")) {
    r.Fail("latitude_deg", "only with time_of_day_h");
  }
  if (auto d = r.OptionalVector("sun_direction", 3)) {
    if (d->norm() < 1e-9) r.Fail("sun_direction", "must not be the zero vector");
    l.sun_direction = d->normalized();
  }
  l.sun_color = GetColor(r, "sun_color", l.sun_color, 10.0);
  l.ambient = GetColor(r, "ambient", l.ambient, 10.0);
  l.sky_zenith = GetColor(r, "sky_zenith", l.sky_zenith);
  l.sky_horizon = GetColor(r, "sky_horizon", l.sky_horizon);
  l.lamp_level = r.GetInRange("lamp_level", 0.0, 1.0, l.lamp_level);
  r.Finish();
}

}  // namespace simloc::sim
