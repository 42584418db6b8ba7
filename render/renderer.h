// Renderer: off-screen rasterisation of a static scene of generic triangle meshes into RGB and metric depth
// images, through OSMesa (software GL 4.5 core on llvmpipe; no display, no GPU). Knows nothing of worlds,
// Bullet or sim/: sim/render_scene.h turns a world into the plain Scene below.
//
// Pixel convention (the OpenCV / ROS one): image pixel (col, row) has its centre at (u, v) = (col, row), top
// row first, so a point X in the optical frame (z forward, x right, y down) lands at
//   u = fx * X.x / X.z + cx,   v = fy * X.y / X.z + cy
// and is drawn in pixel (round(u), round(v)). GL's window pixel centres sit at integer + 0.5; the projection
// built from the intrinsics accounts for that half-pixel shift, and it also maps image rows top-down onto GL
// rows bottom-up, so the read-back buffer is already top-row-first (no flip copy, see renderer.cc).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace simloc::render {

struct RendererParams {
  int width_px = 720;   // initial framebuffer size; Render() resizes to each camera's size as needed
  int height_px = 576;
  // llvmpipe rasteriser threads (LP_NUM_THREADS). Mesa reads it once per process, when the first renderer is
  // created; an LP_NUM_THREADS already in the environment wins.
  int threads = 2;
  int shadow_map_px = 4096;  // edge of the sun's shadow map; 0 disables shadows
  // Bake the lamps' diffuse light into a lightmap when the lamps change (false: shade it per pixel, as a
  // reference for tests and benchmarks; the images differ by the lightmap's interpolation only).
  bool bake_lamp_light = true;
  // With bake_lamp_light: also bake the sun's shadow-map visibility into the lightmap once per sun direction
  // (false: look the shadow map up per pixel). The lightmapped draws then need no shadow lookup; shadow edges
  // are those of the shadow map filtered over the lightmap's 1/16 m texels.
  bool bake_sun_light = true;
  // Hand the frame's draws to llvmpipe's rasteriser threads in pieces of about this many triangles (glFlush),
  // so that they rasterise one piece while this thread still transforms and bins the next; 0: the whole frame
  // at the read-back, when this thread's part and the rasterisers' run one after the other. Same images.
  // Off by default: under load it cost about 3-5 % more CPU time per frame, and its wall-time gain (it lets the
  // idle core work) cannot be measured under load: `simloc bench render --baseline flush-N` on a quiet machine.
  int flush_triangles = 0;
  // Static meshes larger than 1.5 cells and of at least split_min_triangles triangles are drawn as pieces at most
  // this long on a side (consecutive runs of their connected triangles, in their order), so that the view frustum
  // culls the pieces it does not see: fewer vertices shaded and clipped on the GL thread, and lamps and sunlight
  // assigned per piece. Same depth; colour within 2 grey levels. 0: one draw per mesh
  // (`simloc bench render --baseline no-split`).
  double split_cell_m = 4.0;
  int split_min_triangles = 64;
};

// An RGB8 image, row-major, top row first.
struct TextureImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgb;
};

struct RenderMaterial {
  Eigen::Vector3f base_color{0.7f, 0.7f, 0.7f};  // linear; multiplies the texture (sRGB, decoded to linear)
  int texture = -1;                               // index into Scene::textures; -1: flat colour
  float roughness = 0.8f;                         // 0 sharp highlight .. 1 fully diffuse
  float specular = 0.2f;                          // highlight strength
  // Light the surface gives off by itself (linear), added to the light falling on it, so it multiplies the
  // albedo (a glowing screen or window view keeps its picture): lamp panels, the daylight seen through a window. A lamp's is scaled by Lighting::lamp_emission, a daylight one by the sun's colour.
  Eigen::Vector3f emissive{0.0f, 0.0f, 0.0f};
  bool emissive_daylight = false;
  bool casts_shadow = true;  // false: left out of the sun's shadow map (window panes let the sun through)
};

// One indexed triangle list in the world frame. Triangles wind counter-clockwise seen from the side the
// normals point to. Each mesh is one draw call (a large static one is drawn in pieces: RendererParams::split_cell_m),
// culled against the view frustum by its bounds, so split large connected surfaces (terrain) into chunks.
// A coarser index list over the same vertices, used when the camera is at least min_distance_m from the
// mesh's bounding box (perspective views only; overviews and the shadow map use the full mesh).
struct MeshLod {
  double min_distance_m = 0.0;
  std::vector<uint32_t> indices;
};

struct RenderMesh {
  std::vector<Eigen::Vector3f> positions_world_m;
  std::vector<Eigen::Vector3f> normals_world;
  std::vector<Eigen::Vector2f> uvs;  // texture coordinates; repeats wrap
  std::vector<uint32_t> indices;
  std::vector<MeshLod> lods;  // optional, by increasing min_distance_m
  int material = 0;
  bool double_sided = false;  // false: back faces are culled
  bool decal = false;         // drawn with a depth offset so it wins over coplanar geometry (paths on terrain)
  // -1: static, positions and normals in the world frame. >= 0: a movable mesh whose positions and normals are
  // in the frame of node `node` (Scene::node_poses_world, Renderer::SetNodePoses), e.g. a walking person's leg.
  // Movable meshes are drawn like the others but cast no sun shadow (the shadow map is static).
  int node = -1;
};

struct Scene {
  std::vector<TextureImage> textures;
  std::vector<RenderMaterial> materials;
  std::vector<RenderMesh> meshes;
  std::vector<Eigen::Isometry3d> node_poses_world;  // T_world_node of every node the meshes refer to, at upload
};

// A local light (a ceiling lamp): radiance `color` at 1 m, falling off with the inverse square of the distance
// and smoothly to zero at range_m. spread 0 emits equally in all directions, 1 with a cosine lobe about
// direction_world (a downward panel). Only points inside bounds_world are lit (the lamp's room; an empty box:
// everywhere), which stands in for the walls' shadows: local lights cast no shadow maps.
struct PointLight {
  Eigen::Vector3f position_world_m{0.0f, 0.0f, 2.5f};
  Eigen::Vector3f color{1.0f, 1.0f, 1.0f};
  float range_m = 8.0f;
  Eigen::Vector3f direction_world{0.0f, 0.0f, -1.0f};
  float spread = 1.0f;
  Eigen::AlignedBox3f bounds_world;
};

// At most this many local lights are shaded per frame (the first ones of Lighting::lights).
constexpr int kMaxPointLights = 16;

struct Lighting {
  Eigen::Vector3f sun_direction_world{-0.4f, -0.3f, -0.85f};  // direction the light travels
  Eigen::Vector3f sun_color{1.0f, 0.97f, 0.9f};
  Eigen::Vector3f ambient{0.35f, 0.37f, 0.4f};
  Eigen::Vector3f sky_zenith{0.35f, 0.55f, 0.9f};
  Eigen::Vector3f sky_horizon{0.8f, 0.87f, 0.95f};
  bool shadows = true;
  float haze_per_m = 0.002f;  // aerial perspective: fraction of the horizon colour mixed in per metre
  // No shadows (see PointLight). Their diffuse light is baked into a lightmap per lamp setup (exact at its
  // texels, bilinear between them at 1/16 m; RendererParams::bake_lamp_light), highlights on glossy materials
  // (specular * (1 - roughness) >= 0.11) are shaded per pixel.
  std::vector<PointLight> lights;
  float lamp_emission = 1.0f;      // scales the lamp materials' emissive colour (0: the lamps are off)
};

// A camera producing images of width x height pixels. kPinhole: the pinhole model in the header comment.
// kOrthographic: u = fx * X.x + cx, v = fy * X.y + cy with fx, fy in pixels per metre (top-down overviews).
// Depth is clipped to [near_m, far_m].
struct CameraModel {
  enum class Projection { kPinhole, kOrthographic };
  Projection projection = Projection::kPinhole;
  int width_px = 720;
  int height_px = 576;
  double fx_px = 623.5, fy_px = 623.5, cx_px = 359.5, cy_px = 287.5;
  double near_m = 0.05;
  double far_m = 500.0;
};

// Column-major GL clip-from-optical matrix for the camera (GL depth range [-1, 1], window rows = image rows).
Eigen::Matrix4d GlProjectionFromCamera(const CameraModel& camera);

// Throws std::invalid_argument for a camera the renderer cannot draw (sizes, focal lengths, near/far).
void ValidateCamera(const CameraModel& camera);

struct RenderOutput {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgb;    // 3 bytes per pixel, top row first; empty when not requested
  std::vector<float> depth_m;  // z along the optical axis, 0 where nothing (sky) was hit; empty when not requested
};

struct RenderOptions {
  bool color = true;
  bool depth = true;
};

// Owns one OSMesa context. Not thread-safe: use one renderer per thread. The scene is uploaded once and
// then drawn from as many poses as wanted.
class Renderer {
 public:
  virtual ~Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the scene (vertex buffers, mip-mapped textures), replacing any previous one.
  // Throws std::invalid_argument for inconsistent meshes (index out of range, array sizes, bad material).
  virtual void SetScene(const Scene& scene) = 0;
  // Moves the scene's nodes (RenderMesh::node) for later Render() calls: one pose per node, T_world_node, as
  // many as Scene::node_poses_world. Cheap: only the movable meshes' vertices are transformed and re-uploaded.
  // Throws std::invalid_argument for a wrong count or a non-finite pose.
  virtual void SetNodePoses(const std::vector<Eigen::Isometry3d>& T_world_node) = 0;
  // Sun, ambient and sky used by later Render() calls; the shadow map is rebuilt lazily when the sun moves, the
  // lamp lightmap when the lamps change (about 1 s for the office's 32k triangles on one core).
  virtual void SetLighting(const Lighting& lighting) = 0;
  // T_world_camera: pose of the optical frame (z forward, x right, y down) in the world frame.
  virtual RenderOutput Render(const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                              const RenderOptions& options = {}) = 0;
  // Renderer and GL version strings, for logs and benchmarks.
  virtual std::string Description() const = 0;

 protected:
  Renderer() = default;
};

// Throws std::runtime_error when no OSMesa GL 3.3+ core context can be created.
std::unique_ptr<Renderer> MakeOsmesaRenderer(const RendererParams& params = {});

}  // namespace simloc::render
