// WorldDescription: the one plain description of a world's geometry, materials and light, parsed from
// worlds/*.yaml. The Bullet world, the exact ray caster, the render meshes, the map builders and the mesh
// export are all built from it, so they agree by construction. Immutable after loading.
//
// Composite objects (tree, building, bridge, wall, pole, ramp) and scatter directives are expanded by the
// loader into primitive shapes; each shape remembers the object it came from.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace simloc::sim {

// Procedural texture kinds understood by the renderer's texture generator; kNone is a flat colour.
enum class TextureKind { kNone, kBrick, kConcrete, kBark, kFoliage, kGrass, kAsphalt, kWood, kCarpet, kPaintedWall,
                         kPoster, kMetal, kTile, kBooks, kBinders, kWhiteboard, kScreen, kKeyboard, kWindowView,
                         kSign, kCarpetTiles, kRadiator, kWallPlate, kNoticeBoard };

struct Material {
  std::string name;
  Eigen::Vector3d color_rgb{0.7, 0.7, 0.7};  // linear 0..1, the texture's mean tint
  TextureKind texture = TextureKind::kNone;
  double texture_scale_m = 1.0;  // world metres per texture repeat
  uint32_t texture_seed = 0;     // posters with different seeds have different content
  double roughness = 0.8;        // 0 mirror-like highlight .. 1 fully diffuse
  // Light the surface gives off (linear): a lamp panel (scaled by Lighting::lamp_level) or, when
  // emissive_daylight, the daylight seen through a window pane (scaled by the sun's colour).
  Eigen::Vector3d emissive_rgb{0.0, 0.0, 0.0};
  bool emissive_daylight = false;
  bool casts_shadow = true;  // false: the sun shines through it (window panes)
};

// Terrain: a regular grid of heights. Sample (i, j) sits at x = origin_x_m + i * cell_m,
// y = origin_y_m + j * cell_m; heights_m[j * cols + i]. Between samples the surface is two triangles per
// quad, split along the diagonal from (i, j) to (i + 1, j + 1), so every consumer sees the same surface.
// In Bullet this is btHeightfieldTerrainShape with flipQuadEdges = true (its default, false, uses the other
// diagonal; tests/sim/world_raycaster_test.cc checks both). Use the typed `const float*` constructor: the
// legacy (void*, PHY_FLOAT) one reads doubles under BT_USE_DOUBLE_PRECISION.
struct Heightfield {
  int cols = 0;  // samples along x
  int rows = 0;  // samples along y
  double cell_m = 1.0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<float> heights_m;
  int material = 0;

  double max_x_m() const { return origin_x_m + (cols - 1) * cell_m; }
  double max_y_m() const { return origin_y_m + (rows - 1) * cell_m; }
  float At(int i, int j) const { return heights_m[static_cast<std::size_t>(j) * cols + i]; }
  // Height of the triangulated surface at (x, y); clamps to the border outside the grid.
  double HeightAt(double x_m, double y_m) const;
};

enum class ShapeKind { kBox, kCylinder, kSphere, kCapsule };

// A primitive centred at the origin of its own frame. Cylinders and capsules have their axis along local z.
struct Shape {
  ShapeKind kind = ShapeKind::kBox;
  Eigen::Isometry3d T_world_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Constant(0.5);  // box
  double radius_m = 0.5;       // cylinder, sphere, capsule
  double half_height_m = 0.5;  // cylinder: half its length; capsule: half the length of its straight part
  int material = 0;
  int object = -1;  // index into WorldDescription::objects
};

// Bookkeeping for the composite a group of shapes came from (for rendering, debugging and tests).
struct WorldObject {
  std::string kind;  // "box", "tree", "building", "bridge", "wall", "pole", "ramp", ...
  std::string name;  // from the file, or kind + index
  int first_shape = 0;
  int num_shapes = 0;
};

// A named polyline on the ground (a paved path, a corridor): rendered with its material over the terrain,
// and usable by scenarios as a route (`route: {path: NAME}`). Points are (x, y) in the world frame.
struct WorldPath {
  std::string name;
  std::vector<Eigen::Vector2d> points_m;
  bool closed = false;
  double width_m = 3.0;
  int material = 0;
  double LengthM() const;
  // Distance from `point_m` to the polyline (closing segment included when closed); when `arclength_m` is
  // given it receives the arclength of the nearest point along the path.
  double DistanceM(const Eigen::Vector2d& point_m, double* arclength_m = nullptr) const;
  // The point at `arclength_m` along the path (wrapped for closed paths, clamped for open ones).
  Eigen::Vector2d PointAt(double arclength_m) const;
};

// A ceiling lamp (from a ceiling_light object): a local light for the camera, radiance `color` at 1 m with an
// inverse-square falloff windowed to range_m, a lobe about `direction` (spread 0: all round, 1: cosine), and
// lighting only points inside `bounds` (its room; empty: everywhere). The laser does not see light.
struct Lamp {
  std::string name;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d color{1.0, 1.0, 1.0};
  double range_m = 8.0;
  Eigen::Vector3d direction{0.0, 0.0, -1.0};
  double spread = 0.6;
  Eigen::AlignedBox3d bounds;
};

struct Lighting {
  Eigen::Vector3d sun_direction{-0.4, -0.3, -0.85};  // direction the light travels, world frame (normalised)
  Eigen::Vector3d sun_color{1.0, 0.97, 0.9};
  Eigen::Vector3d ambient{0.35, 0.37, 0.4};
  Eigen::Vector3d sky_zenith{0.35, 0.55, 0.9};
  Eigen::Vector3d sky_horizon{0.8, 0.87, 0.95};
  std::vector<Lamp> lamps;  // the lamps that are on or dimmed
  double lamp_level = 1.0;  // 0..1 scales every lamp and lamp panel (0: all lights off)
};

// A person who walks along a route (`people:` in the world file, docs/formats.md). People move, so they are not
// in `shapes`: nothing static sees them (the maps, the static ray-cast grid, the static render meshes, the static
// Bullet bodies). The laser, the camera and Bullet place them every tick where sim/world/walking_people.h says
// they are at that sim time, a pure function of the time (no random numbers), so runs stay reproducible.
struct WalkingPerson {
  enum class Mode { kLoop, kPingPong };
  enum class Limb { kBody, kLeftLeg, kRightLeg, kLeftArm, kRightArm };
  struct Part {
    Shape shape;  // T_world_shape is T_person_shape here: standing still, facing local +x, feet at z = 0
    Limb limb = Limb::kBody;
  };
  std::string name;
  std::vector<Eigen::Vector2d> route_m;  // >= 2 points, world frame (x, y); the feet stand on the terrain
  bool closed = false;                   // loop mode: the route joins its last point to its first
  Mode mode = Mode::kLoop;
  double speed_mps = 1.2;        // along the route, -3..3 (< 0: against its direction; 0: stands at start_offset_m)
  double start_offset_m = 0.0;   // arclength along the route at t = 0
  double height_m = 1.75;
  double stride_m = 0.7;         // one step; the legs swing once per two strides
  double leg_swing_rad = 0.35;   // amplitude of the legs' swing about the hips while walking
  double arm_swing_rad = 0.3;    // amplitude of the arms' swing about the shoulders (opposite the legs)
  std::vector<Part> body;        // the person's primitives, built by the loader (PersonBody)
};

struct WorldDescription {
  std::string name;
  std::filesystem::path source;  // the YAML it came from (empty when built in code)
  // Every file the world was read from: `source`, then the worlds it includes (`include:`), outermost first.
  // Caches key on the bytes of all of them.
  std::vector<std::filesystem::path> source_files;
  uint32_t seed = 0;
  Heightfield terrain;
  std::vector<Material> materials;  // index 0 always exists
  std::vector<Shape> shapes;
  std::vector<WorldObject> objects;
  std::vector<WorldPath> paths;
  Lighting lighting;
  std::vector<WalkingPerson> people;  // moving: not in shapes, objects or Bounds() (see WalkingPerson)

  int FindMaterial(const std::string& name) const;  // -1 when absent
  const WorldPath* FindPath(const std::string& name) const;  // nullptr when absent
  // Axis-aligned bounds of everything, world frame.
  Eigen::AlignedBox3d Bounds() const;
};

// World-frame axis-aligned bounding box of one shape.
Eigen::AlignedBox3d ShapeBounds(const Shape& shape);

}  // namespace simloc::sim
