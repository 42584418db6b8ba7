// OSMesa implementation of Renderer: one VBO/IBO for the static scene, an off-screen framebuffer with an
// RGBA8 colour target and an R32F target that receives the optical-frame z of each fragment (exact metric
// depth, no depth-buffer linearisation round trip), a sky pass, and a sun shadow map covering the whole scene
// that is rendered once per sun direction (the scene is static), so shadows cost one lookup per fragment.
// Each frame: a depth-only pre-pass, then one shading pass in which every pixel is shaded once, each draw with
// only the lamps that can reach it. The lamps' diffuse light is baked once per lamp setup into a lightmap
// (internal/lightmap.h) and the sun's shadow-map visibility into its alpha once per sun direction, so per pixel
// only the sun's n.l, glossy highlights and two texture fetches remain on lightmapped draws, and draws the sun
// never reaches skip the sun's terms. Large static meshes are drawn as pieces (SplitMeshByCell) that the view
// frustum culls one by one (see docs/benchmarks.md for what each step saved).
#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>

#include "render/internal/gl_api.h"
#include "render/internal/lightmap.h"
#include "render/internal/osmesa_context.h"

namespace simloc::render {

Eigen::Matrix4d GlProjectionFromCamera(const CameraModel& c) {
  const double w = c.width_px, h = c.height_px, n = c.near_m, f = c.far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  // Window x = u + 0.5 and window y = v + 0.5: GL pixel centres are at +0.5, and image row v is GL row v, so
  // the GL framebuffer's bottom row is the image's top row and glReadPixels returns top-row-first.
  if (c.projection == CameraModel::Projection::kPinhole) {
    P(0, 0) = 2.0 * c.fx_px / w;
    P(0, 2) = 2.0 * (c.cx_px + 0.5) / w - 1.0;
    P(1, 1) = 2.0 * c.fy_px / h;
    P(1, 2) = 2.0 * (c.cy_px + 0.5) / h - 1.0;
    P(2, 2) = (f + n) / (f - n);
    P(2, 3) = -2.0 * f * n / (f - n);
    P(3, 2) = 1.0;
  } else {
    P(0, 0) = 2.0 * c.fx_px / w;
    P(0, 3) = 2.0 * (c.cx_px + 0.5) / w - 1.0;
    P(1, 1) = 2.0 * c.fy_px / h;
    P(1, 3) = 2.0 * (c.cy_px + 0.5) / h - 1.0;
    P(2, 2) = 2.0 / (f - n);
    P(2, 3) = -(f + n) / (f - n);
    P(3, 3) = 1.0;
  }
  return P;
}

void ValidateCamera(const CameraModel& c) {
  if (c.width_px < 1 || c.height_px < 1 || c.width_px > 8192 || c.height_px > 8192) {
    throw std::invalid_argument("image size must be 1..8192 pixels per side");
  }
  if (!(c.fx_px > 0) || !(c.fy_px > 0) || !std::isfinite(c.fx_px) || !std::isfinite(c.fy_px)) {
    throw std::invalid_argument("focal lengths fx, fy must be positive and finite");
  }
  if (!std::isfinite(c.cx_px) || !std::isfinite(c.cy_px)) throw std::invalid_argument("cx, cy must be finite");
  if (!(c.near_m > 0) || !(c.far_m > c.near_m) || !std::isfinite(c.far_m)) {
    throw std::invalid_argument("need 0 < near_m < far_m");
  }
}

namespace {

using internal::GlApi;

// Lamp highlights are shaded per pixel only on materials with specular * (1 - roughness) at least this (glossy:
// steel, screens, whiteboards, plastic, painted frames). On rougher ones (walls 0.04, wood and desks 0.08-0.1)
// a lamp's highlight peaks at a few per cent of its diffuse light, and shading it would cost nearly the whole
// per-pixel lamp loop that the lightmap saves; the sun's highlight stays on every specular material.
constexpr float kLampHighlightMin = 0.11f;
// Lightmap density: texels per metre (the lamp light varies over metres; 16 keeps the bilinear error of the
// inverse-square falloff under about 0.5 % at 1 m from a lamp).
constexpr float kLightmapTexelsPerM = 16.0f;

// Lighting is evaluated per pixel: the sun (diffuse, Blinn-Phong highlight, shadow-map lookup), a hemisphere
// ambient, and up to kMaxPointLights local lamps, each with an inverse-square falloff windowed to its range, a
// cosine lobe and a box it is confined to (its room). Only the haze is interpolated from the vertices. On
// llvmpipe the fragment shader dominates the frame time; the loop runs over the draw's lamps only, and for
// lightmapped draws (BAKED) adds only the highlights of glossy materials.
constexpr const char* kSceneVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec2 a_lightmap_uv;
uniform mat4 u_clip_from_world;
uniform mat4 u_camera_from_world;
uniform float u_haze_per_m;
uniform vec3 u_camera_world;
uniform int u_orthographic;
out vec2 v_uv;
out vec2 v_lightmap_uv;
out float v_depth;
out vec3 v_world;
out vec3 v_normal;
out float v_haze;
invariant gl_Position;
void main() {
  vec4 p = vec4(a_position, 1.0);
  gl_Position = u_clip_from_world * p;
  v_uv = a_uv;
  v_lightmap_uv = a_lightmap_uv;
  v_depth = (u_camera_from_world * p).z;
  v_world = a_position;
  v_normal = a_normal;
  float dist = u_orthographic == 0 ? length(u_camera_world - a_position) : 0.0;
  v_haze = 1.0 - exp(-u_haze_per_m * dist);
}
)";

// Compiled per (SPECULAR, NUM_LIGHTS) on first use. SPECULAR 0 for materials without highlights (specular 0 or
// roughness 1: carpet, fabric, window views): llvmpipe runs both sides of a branch under a mask, so a skipped
// branch still costs. NUM_LIGHTS is the draw's lamp count (AssignLamps): a constant trip count lets the loop
// be unrolled with constant array indices, where a uniform count made llvmpipe fetch each lamp's uniforms
// lane by lane. BAKED 1 for draws whose lamp diffuse light is in the lightmap (internal/lightmap.h): the loop
// then adds only highlights, and runs only for glossy materials (kLampHighlightMin). SUN 0 for lightmapped
// draws that no sunlight reaches (their lightmap's sun visibility is 0 everywhere: most of an office, lit through
// a few windows): their sun terms are exactly 0, so they are left out.
constexpr const char* kSceneFragmentShader = R"(
#define MAX_LIGHTS 16
in vec2 v_uv;
#if BAKED
in vec2 v_lightmap_uv;
uniform sampler2D u_lightmap;
uniform float u_lightmap_scale;
#endif
in float v_depth;
in vec3 v_world;
in vec3 v_normal;
in float v_haze;
uniform sampler2D u_texture;
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_shadow_from_world;
uniform float u_shadow_normal_offset_m;
uniform int u_has_texture;
uniform int u_has_shadow;
uniform vec3 u_base_color;
uniform vec3 u_emissive;
uniform float u_roughness;
uniform float u_specular;
uniform vec3 u_to_sun;
uniform vec3 u_sun_color;
uniform vec3 u_ambient;
uniform vec3 u_haze_color;
uniform vec3 u_camera_world;
uniform int u_orthographic;
uniform vec3 u_view_dir_world;
uniform vec3 u_light_pos[MAX_LIGHTS];
uniform vec3 u_light_color[MAX_LIGHTS];
uniform vec3 u_light_dir[MAX_LIGHTS];
uniform float u_light_spread[MAX_LIGHTS];
uniform float u_light_inv_range2[MAX_LIGHTS];
uniform vec3 u_light_box_min[MAX_LIGHTS];
uniform vec3 u_light_box_max[MAX_LIGHTS];
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
// max(c, 0)^s, the Blinn-Phong lobe, as exp(s ln c) with ln c ~ 2 (c - 1) / (c + 1) (relative error in ln c
// under 0.4 % for c >= 0.7, where the lobe still shows; at most 1 grey level off in the images), which saves
// llvmpipe's log2 polynomial.
float SpecPow(float c, float s) {
  c = max(c, 0.0);
  return exp2(s * 2.88539008 * (c - 1.0) / (c + 1.0));
}
void main() {
  vec3 albedo = u_base_color;
  if (u_has_texture != 0) {
    vec3 t = texture(u_texture, v_uv).rgb;  // sqrt(linear albedo): UploadGamma2Texture
    albedo *= t * t;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // double-sided meshes: light the side that is seen
  vec3 to_eye = u_orthographic == 0 ? normalize(u_camera_world - v_world) : -u_view_dir_world;
  float shininess = mix(256.0, 6.0, u_roughness);
  float spec_k = u_specular * (1.0 - u_roughness);
  // Sun.
  vec3 diffuse = u_ambient * (0.7 + 0.3 * n.z);
  vec3 highlight = vec3(0.0);
#if BAKED
  // Lamps' diffuse light (rgb) and, with BAKED_SUN, the sun's shadow-map visibility (alpha) from the lightmap.
  vec4 baked = texture(u_lightmap, v_lightmap_uv);

  diffuse += baked.rgb * baked.rgb * u_lightmap_scale;  // gamma 2: internal::DecodeLightmapSample
#endif
#if SUN
  float ndl = dot(n, u_to_sun);
  if (ndl > 0.0) {
    float lit = 1.0;
#if BAKED && BAKED_SUN
    if (u_has_shadow != 0) lit = baked.a;
#else
    if (u_has_shadow != 0) {
      // Normal offset: look the occluder up from slightly off the surface, which removes shadow acne.
      vec3 s = (u_shadow_from_world * vec4(v_world + n * u_shadow_normal_offset_m, 1.0)).xyz;
      lit = texture(u_shadow_map, s);
    }
#endif
    diffuse += u_sun_color * (ndl * lit);
#if SPECULAR
    highlight += u_sun_color * (lit * spec_k * SpecPow(dot(n, normalize(u_to_sun + to_eye)), shininess));
#endif
  }
#endif
  // Lamps: diffuse light per pixel unless BAKED; highlights per pixel.
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 d = u_light_pos[i] - v_world;
    float d2 = max(dot(d, d), 0.04);
    float inv_d = inversesqrt(d2);
    vec3 l = d * inv_d;
    float nl = dot(n, l);
    vec3 inside = step(u_light_box_min[i], v_world) * step(v_world, u_light_box_max[i]);
    float x = d2 * u_light_inv_range2[i];
    float window = clamp(1.0 - x * x, 0.0, 1.0);
    float lobe = mix(1.0, max(-dot(l, u_light_dir[i]), 0.0), u_light_spread[i]);
    float k = inside.x * inside.y * inside.z * window * window * lobe * (inv_d * inv_d);
    if (nl > 0.0 && k > 0.0) {
#if !BAKED
      diffuse += u_light_color[i] * (k * nl);
#endif
#if SPECULAR
      highlight += u_light_color[i] * (k * spec_k * SpecPow(dot(n, normalize(l + to_eye)), shininess));
#endif
    }
  }
  vec3 color = albedo * (diffuse + u_emissive) + highlight;  // a glowing surface shows its texture
  color = mix(color, u_haze_color, v_haze);
  // Display encoding with gamma 2 (sqrt): close to sRGB and much cheaper than pow() on llvmpipe.
  o_color = vec4(sqrt(clamp(color, 0.0, 1.0)), 1.0);
  o_depth = v_depth;
}
)";

constexpr const char* kSkyVertexShader = R"(#version 330 core
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 1.0, 1.0);  // on the far plane: drawn only where the scene left the depth clear
}
)";

// Sky colours are display (sRGB) values: they are what the user sees, with no light falling on them.
constexpr const char* kSkyFragmentShader = R"(#version 330 core
uniform mat3 u_world_from_pixel;
uniform vec3 u_to_sun;
uniform vec3 u_sun_color;
uniform vec3 u_sky_zenith;
uniform vec3 u_sky_horizon;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
void main() {
  vec3 d = normalize(u_world_from_pixel * vec3(gl_FragCoord.xy - 0.5, 1.0));
  vec3 c;
  if (d.z >= 0.0) {
    c = mix(u_sky_horizon, u_sky_zenith, pow(d.z, 0.55));
  } else {
    c = u_sky_horizon * mix(1.0, 0.75, min(-d.z * 3.0, 1.0));
  }
  float s = max(dot(d, u_to_sun), 0.0);
  c += u_sun_color * (3.0 * pow(s, 1200.0) + 0.12 * pow(s, 12.0));
  o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
  o_depth = 0.0;
}
)";

constexpr const char* kShadowVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_clip_from_world;
void main() { gl_Position = u_clip_from_world * vec4(a_position, 1.0); }
)";

constexpr const char* kShadowFragmentShader = R"(#version 330 core
void main() {}
)";

// The depth pre-pass: the scene's own vertex transform (invariant, so the depths match the shading pass
// bit for bit) and no fragment work.
constexpr const char* kDepthVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_clip_from_world;
invariant gl_Position;
void main() {
  vec4 p = vec4(a_position, 1.0);
  gl_Position = u_clip_from_world * p;
}
)";

Eigen::Matrix4f ToFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

struct LodRange {
  double min_distance_m = 0.0;
  GLsizei index_count = 0;
  std::size_t index_offset_bytes = 0;
};

struct DrawRange {
  int material = 0;
  bool double_sided = false;
  bool decal = false;
  int specular = 0;  // 1: the material has highlights (the scene program with SPECULAR)
  bool glossy = false;  // highlights strong enough that lamps' highlights are shaded too (kLampHighlightMin)
  GLsizei index_count = 0;
  std::size_t index_offset_bytes = 0;
  // Drawn from the lightmapped buffer (baked_vao_) at baked_offset_bytes (its LODs at the same distance from it).
  bool baked = false;
  std::size_t baked_offset_bytes = 0;
  int lightmap_mesh = -1;  // the draw's mesh in the lightmap bake
  bool sunless = false;    // baked, and no sunlight reaches it (internal::MeshesReachedBySun)
  std::vector<LodRange> lods;
  Eigen::AlignedBox3d bounds_world;
  // The LOD is chosen by the distance to this box: the whole mesh's bounds, shared by all the pieces a mesh is
  // split into (RendererParams::split_cell_m), so that they all switch level together.
  Eigen::AlignedBox3d lod_bounds_world;
  int node = -1;  // RenderMesh::node: a movable draw, left out of the (static) shadow map
};

// A static mesh's triangles split into pieces by space (RendererParams::split_cell_m), keeping their order: the
// index list is cut into consecutive runs, each ended where the next group of triangles connected through shared
// vertices would make the run's bounding box longer than cell_m on a side (a group is never cut, so a box's faces
// and a chart of the lightmap stay in one piece). Each LOD list is cut the same way; piece k draws the k-th run of
// each list (an empty one when a list has fewer). Pieces that share a program are drawn in piece order, so they
// give their triangles in the order of the whole mesh and ties between coplanar faces resolve as before; each
// piece gets the lamps that reach its own bounds and is sunless on its own (AssignLamps, BakeSun).
struct MeshPiece {
  std::vector<uint32_t> indices;
  std::vector<std::vector<uint32_t>> lods;  // per RenderMesh::lods entry
};

std::vector<MeshPiece> SplitMeshByCell(const RenderMesh& m, double cell_m) {
  const std::size_t n = m.positions_world_m.size();
  std::vector<uint32_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<uint32_t>(i);
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  auto unite = [&](const std::vector<uint32_t>& idx) {
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
      const uint32_t a = find(idx[t]);
      for (int k = 1; k < 3; ++k) {
        const uint32_t b = find(idx[t + k]);
        if (a != b) parent[b] = a;
      }
    }
  };
  unite(m.indices);
  for (const MeshLod& lod : m.lods) unite(lod.indices);
  std::vector<Eigen::AlignedBox3f> box(n);
  auto extend = [&](const std::vector<uint32_t>& idx) {
    for (uint32_t v : idx) box[find(v)].extend(m.positions_world_m[v]);
  };
  extend(m.indices);
  for (const MeshLod& lod : m.lods) extend(lod.indices);
  const float cell = static_cast<float>(cell_m);
  auto runs = [&](const std::vector<uint32_t>& idx) {
    std::vector<std::vector<uint32_t>> out;
    Eigen::AlignedBox3f run;
    uint32_t last_group = ~0u;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
      const uint32_t g = find(idx[t]);
      if (g != last_group) {
        const Eigen::AlignedBox3f merged = run.merged(box[g]);
        if (out.empty() || merged.sizes().maxCoeff() > cell) {
          out.emplace_back();
          run = box[g];
        } else {
          run = merged;
        }
        last_group = g;
      }
      out.back().insert(out.back().end(), idx.begin() + static_cast<std::ptrdiff_t>(t),
                        idx.begin() + static_cast<std::ptrdiff_t>(t + 3));
    }
    return out;
  };
  const std::vector<std::vector<uint32_t>> fine = runs(m.indices);
  std::vector<std::vector<std::vector<uint32_t>>> lods;
  std::size_t count = fine.size();
  for (const MeshLod& lod : m.lods) {
    lods.push_back(runs(lod.indices));
    count = std::max(count, lods.back().size());
  }
  std::vector<MeshPiece> pieces(count);
  for (std::size_t k = 0; k < count; ++k) {
    if (k < fine.size()) pieces[k].indices = fine[k];
    pieces[k].lods.resize(m.lods.size());
    for (std::size_t l = 0; l < lods.size(); ++l) {
      if (k < lods[l].size()) pieces[k].lods[l] = lods[l][k];
    }
  }
  return pieces;
}

// A movable mesh's vertices in its node's frame, and where they sit in the vertex buffer.
struct NodeMesh {
  int draw = 0;
  int node = 0;
  std::size_t first_float = 0;  // into the interleaved vertex buffer (8 floats per vertex)
  std::vector<Eigen::Vector3f> positions_node_m, normals_node;
  std::vector<Eigen::Vector2f> uvs;
};

class OsmesaRenderer final : public Renderer {
 public:
  explicit OsmesaRenderer(const RendererParams& params)
      : params_(params), context_(params.threads), gl_(internal::LoadGlApi()) {
    scene_programs_.assign(6 * (kMaxPointLights + 1), 0);
    program_frame_.assign(scene_programs_.size(), 0);
    program_lamps_.assign(scene_programs_.size(), ~0u);
    sky_program_ = LinkProgram(kSkyVertexShader, kSkyFragmentShader);
    shadow_program_ = LinkProgram(kShadowVertexShader, kShadowFragmentShader);
    depth_program_ = LinkProgram(kDepthVertexShader, kShadowFragmentShader);
    gl_.GenVertexArrays(1, &empty_vao_);
    gl_.GenVertexArrays(1, &scene_vao_);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    EnsureFramebuffer(std::max(1, params.width_px), std::max(1, params.height_px));
    CheckGl("initialisation");
  }

  ~OsmesaRenderer() override {
    context_.MakeCurrent();
    ReleaseScene();
    ReleaseFramebuffer();
    if (shadow_texture_ != 0) gl_.DeleteTextures(1, &shadow_texture_);
    if (shadow_fbo_ != 0) gl_.DeleteFramebuffers(1, &shadow_fbo_);
    gl_.DeleteVertexArrays(1, &empty_vao_);
    gl_.DeleteVertexArrays(1, &scene_vao_);
    for (GLuint p : scene_programs_) {
      if (p != 0) gl_.DeleteProgram(p);
    }
    gl_.DeleteProgram(sky_program_);
    gl_.DeleteProgram(shadow_program_);
    gl_.DeleteProgram(depth_program_);
  }

  std::string Description() const override {
    auto str = [&](GLenum e) {
      const GLubyte* s = gl_.GetString(e);
      return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return str(GL_RENDERER) + ", GL " + str(GL_VERSION);
  }

  void SetScene(const Scene& scene) override {
    context_.MakeCurrent();
    ValidateScene(scene);
    ReleaseScene();
    materials_ = scene.materials;
    node_poses_ = scene.node_poses_world;
    nodes_dirty_ = false;

    std::vector<float> vertices;
    std::vector<uint32_t> indices;
    std::size_t total_vertices = 0, total_indices = 0;
    for (const RenderMesh& m : scene.meshes) {
      total_vertices += m.positions_world_m.size();
      total_indices += m.indices.size();
      for (const MeshLod& lod : m.lods) total_indices += lod.indices.size();
    }
    vertices.reserve(total_vertices * 8);
    indices.reserve(total_indices);
    // Draw order grouped by state (material, sidedness, decal last) so texture binds are few; decals after the
    // surfaces they lie on.
    std::vector<int> order(scene.meshes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const RenderMesh& ma = scene.meshes[a];
      const RenderMesh& mb = scene.meshes[b];
      if (ma.decal != mb.decal) return !ma.decal;
      if (ma.material != mb.material) return ma.material < mb.material;
      return ma.double_sided < mb.double_sided;
    });
    scene_bounds_.setEmpty();
    for (int mi : order) {
      const RenderMesh& m = scene.meshes[mi];
      if (m.indices.empty()) continue;
      const uint32_t base = static_cast<uint32_t>(vertices.size() / 8);
      DrawRange range;
      range.material = m.material;
      range.double_sided = m.double_sided;
      range.decal = m.decal;
      {
        const RenderMaterial& mat = scene.materials[m.material];
        const float spec_k = std::max(mat.specular, 0.0f) * (1.0f - std::clamp(mat.roughness, 0.0f, 1.0f));
        range.specular = spec_k > 0.0f ? 1 : 0;
        range.glossy = spec_k >= kLampHighlightMin;
      }
      range.index_offset_bytes = indices.size() * sizeof(uint32_t);
      range.index_count = static_cast<GLsizei>(m.indices.size());
      range.bounds_world.setEmpty();
      range.node = m.node;
      Eigen::Isometry3f T_world_node = Eigen::Isometry3f::Identity();
      if (m.node >= 0) {
        NodeMesh nm;
        nm.draw = static_cast<int>(draws_.size());
        nm.node = m.node;
        nm.first_float = vertices.size();
        nm.positions_node_m = m.positions_world_m;
        nm.normals_node = m.normals_world;
        nm.normals_node.resize(m.positions_world_m.size(), Eigen::Vector3f::UnitZ());
        nm.uvs = m.uvs;
        nm.uvs.resize(m.positions_world_m.size(), Eigen::Vector2f::Zero());
        node_meshes_.push_back(std::move(nm));
        T_world_node = scene.node_poses_world[m.node].cast<float>();
      }
      for (std::size_t v = 0; v < m.positions_world_m.size(); ++v) {
        const Eigen::Vector3f p = T_world_node * m.positions_world_m[v];
        const Eigen::Vector3f n = T_world_node.linear() * (m.normals_world.empty() ? Eigen::Vector3f::UnitZ() : m.normals_world[v]);
        const Eigen::Vector2f uv = m.uvs.empty() ? Eigen::Vector2f::Zero() : m.uvs[v];
        vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), uv.x(), uv.y()});
        range.bounds_world.extend(p.cast<double>());
      }
      range.lod_bounds_world = range.bounds_world;
      if (range.node < 0) scene_bounds_.extend(range.bounds_world);  // the shadow map's extent: static draws
      const Eigen::Vector3d extent = range.bounds_world.sizes();
      const double cell = params_.split_cell_m;
      if (cell > 0 && m.node < 0 && !m.decal && m.indices.size() / 3 >= static_cast<std::size_t>(params_.split_min_triangles) &&
          std::max(extent.x(), std::max(extent.y(), extent.z())) > 1.5 * cell) {
        for (const MeshPiece& piece : SplitMeshByCell(m, cell)) {
          DrawRange pr = range;
          pr.bounds_world.setEmpty();
          pr.lods.clear();
          pr.index_offset_bytes = indices.size() * sizeof(uint32_t);
          pr.index_count = static_cast<GLsizei>(piece.indices.size());
          for (uint32_t idx : piece.indices) {
            indices.push_back(base + idx);
            pr.bounds_world.extend(m.positions_world_m[idx].cast<double>());
          }
          for (std::size_t l = 0; l < m.lods.size(); ++l) {
            LodRange lr;
            lr.min_distance_m = m.lods[l].min_distance_m;
            lr.index_offset_bytes = indices.size() * sizeof(uint32_t);
            lr.index_count = static_cast<GLsizei>(piece.lods[l].size());
            for (uint32_t idx : piece.lods[l]) {
              indices.push_back(base + idx);
              pr.bounds_world.extend(m.positions_world_m[idx].cast<double>());
            }
            pr.lods.push_back(lr);
          }
          draws_.push_back(pr);
        }
        continue;
      }
      for (uint32_t idx : m.indices) indices.push_back(base + idx);
      for (const MeshLod& lod : m.lods) {
        LodRange lr;
        lr.min_distance_m = lod.min_distance_m;
        lr.index_offset_bytes = indices.size() * sizeof(uint32_t);
        lr.index_count = static_cast<GLsizei>(lod.indices.size());
        for (uint32_t idx : lod.indices) indices.push_back(base + idx);
        range.lods.push_back(lr);
      }
      draws_.push_back(range);
    }

    BindVao(scene_vao_);
    gl_.GenBuffers(1, &vbo_);
    gl_.GenBuffers(1, &ibo_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                   GL_STATIC_DRAW);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
                   indices.data(), GL_STATIC_DRAW);
    constexpr GLsizei kStride = 8 * sizeof(float);
    gl_.EnableVertexAttribArray(0);
    gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(0));
    gl_.EnableVertexAttribArray(1);
    gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(3 * sizeof(float)));
    gl_.EnableVertexAttribArray(2);
    gl_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, kStride, reinterpret_cast<const void*>(6 * sizeof(float)));
    BindVao(0);
    // Kept for the lamp lightmap, which re-charts the lamp-lit draws when the lamps change (BakeLamps).
    cpu_vertices_ = std::move(vertices);
    cpu_indices_ = std::move(indices);

    textures_.resize(scene.textures.size(), 0);
    if (!textures_.empty()) gl_.GenTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
      const TextureImage& img = scene.textures[t];
      gl_.BindTexture(GL_TEXTURE_2D, textures_[t]);
      UploadGamma2Texture(img);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      // Nearest-mip filtering (half the texel fetches of trilinear on llvmpipe) blurs by up to a level; a
      // negative bias gives that sharpness back at the cost of slight shimmer on distant ground.
      const float lod_bias = -0.5f;
      gl_.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &lod_bias);
    }
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    rgba_scratch_.clear();
    rgba_scratch_.shrink_to_fit();
    shadow_valid_ = false;
    lamps_dirty_ = true;
    baked_lights_valid_ = false;
    CheckGl("scene upload");
  }

  void SetNodePoses(const std::vector<Eigen::Isometry3d>& T_world_node) override {
    if (T_world_node.size() != node_poses_.size()) {
      throw std::invalid_argument("SetNodePoses: " + std::to_string(T_world_node.size()) + " poses for " +
                                  std::to_string(node_poses_.size()) + " nodes");
    }
    for (const Eigen::Isometry3d& T : T_world_node) {
      if (!T.matrix().allFinite()) throw std::invalid_argument("SetNodePoses: pose not finite");
    }
    node_poses_ = T_world_node;
    nodes_dirty_ = !node_meshes_.empty();
  }

  void SetLighting(const Lighting& lighting) override {
    const bool sun_moved = !(lighting.sun_direction_world == lighting_.sun_direction_world);
    if (sun_moved || lighting.shadows != lighting_.shadows) shadow_valid_ = false;
    lighting_ = lighting;
    lamps_dirty_ = true;
    std::fill(program_lamps_.begin(), program_lamps_.end(), ~0u);
  }

  RenderOutput Render(const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                      const RenderOptions& options) override {
    ValidateCamera(camera);
    context_.MakeCurrent();
    if (nodes_dirty_) UploadNodeMeshes();
    const bool shadows = lighting_.shadows && params_.shadow_map_px > 0 && !draws_.empty();
    if (shadows && !shadow_valid_) RenderShadowMap();
    EnsureFramebuffer(camera.width_px, camera.height_px);

    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl_.DrawBuffers(2, buffers);
    gl_.Viewport(0, 0, camera.width_px, camera.height_px);
    const float zero[4] = {0, 0, 0, 1};
    // Overviews have no sky pass: whatever lies outside the world shows the horizon colour, not black.
    const float background[4] = {lighting_.sky_horizon.x(), lighting_.sky_horizon.y(), lighting_.sky_horizon.z(), 1};
    // A perspective frame needs no colour clear: every pixel gets the scene or the sky (the sky pass fills
    // whatever the depth target's clear value 0 shows was not drawn).
    if (camera.projection == CameraModel::Projection::kOrthographic) gl_.ClearBufferfv(GL_COLOR, 0, background);
    gl_.ClearBufferfv(GL_COLOR, 1, zero);
    gl_.ClearDepth(1.0);
    gl_.Clear(GL_DEPTH_BUFFER_BIT);
    triangles_unflushed_ = 0;

    const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
    const Eigen::Matrix4d P = GlProjectionFromCamera(camera);
    const Eigen::Matrix4d clip_from_world = P * T_camera_world.matrix();
    const Eigen::Vector3f to_sun = -lighting_.sun_direction_world.normalized();
    const bool ortho = camera.projection == CameraModel::Projection::kOrthographic;

    // Scene.
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.DepthMask(GL_TRUE);
    // World-CCW triangles come out clockwise in the window because image rows run down GL's y axis.
    gl_.FrontFace(GL_CW);
    gl_.CullFace(GL_BACK);
    // Visible draws front to back, so early depth rejection skips most hidden fragments.
    visible_.clear();
    const Eigen::Vector3d eye = T_world_camera.translation();
    for (std::size_t i = 0; i < draws_.size(); ++i) {
      const DrawRange& d = draws_[i];
      if (!BoxInFrustum(d.bounds_world, clip_from_world)) continue;
      const double dist = ortho ? (T_camera_world * d.bounds_world.center()).z()
                                : d.bounds_world.squaredExteriorDistance(eye);
      visible_.emplace_back(dist, static_cast<int>(i));
    }
    std::sort(visible_.begin(), visible_.end());
    const Eigen::Matrix4f clip_from_world_f = ToFloat(clip_from_world);
    int cull_state = -1;
    int decal_state = -1;
    if (lamps_dirty_) AssignLamps();
    if (shadows && lightmap_texture_ != 0 && params_.bake_sun_light && !sun_baked_) BakeSun();
    frame_shadows_ = shadows;
    bound_vao_ = ~0u;  // whatever is bound, bind again
    BindVao(scene_vao_);
    // Depth pre-pass: lay down the nearest depth everywhere first, so that the shading pass (depth test
    // LEQUAL, no depth writes) shades each pixel once; on llvmpipe the fragment shader is nearly all of the
    // frame time, and sorting alone still shades what a later, nearer draw covers.
    {
      gl_.UseProgram(depth_program_);
      gl_.UniformMatrix4fv(Loc(depth_program_, "u_clip_from_world"), 1, GL_FALSE, clip_from_world_f.data());
      gl_.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      for (const auto& [dist, index] : visible_) {
        if (!draws_[index].decal) Draw(draws_[index], eye, ortho, cull_state, decal_state);
      }
      gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      gl_.DepthFunc(GL_LEQUAL);
      gl_.DepthMask(GL_FALSE);
      if (params_.flush_triangles > 0) Flush();  // the rasterisers lay the depth down while the shading is binned
    }
    const Eigen::Matrix4f camera_from_world_f = ToFloat(T_camera_world.matrix());
    // Haze fades towards the horizon colour in linear light.
    const Eigen::Vector3f haze_linear = lighting_.sky_horizon.array().max(0.0f).square().matrix();
    ++frame_;
    auto set_frame_uniforms = [&](GLuint prog) {
      gl_.UniformMatrix4fv(Loc(prog, "u_clip_from_world"), 1, GL_FALSE, clip_from_world_f.data());
      gl_.UniformMatrix4fv(Loc(prog, "u_camera_from_world"), 1, GL_FALSE, camera_from_world_f.data());
      gl_.UniformMatrix4fv(Loc(prog, "u_shadow_from_world"), 1, GL_FALSE, shadow_from_world_.data());
      gl_.Uniform1i(Loc(prog, "u_texture"), 0);
      gl_.Uniform1i(Loc(prog, "u_shadow_map"), 1);
      gl_.Uniform1i(Loc(prog, "u_lightmap"), 2);
      gl_.Uniform1f(Loc(prog, "u_lightmap_scale"), lightmap_scale_);
      gl_.Uniform1i(Loc(prog, "u_has_shadow"), shadows ? 1 : 0);
      gl_.Uniform1f(Loc(prog, "u_shadow_normal_offset_m"), shadow_normal_offset_m_);
      SetVec3(prog, "u_to_sun", to_sun);
      SetVec3(prog, "u_sun_color", lighting_.sun_color);
      SetVec3(prog, "u_ambient", lighting_.ambient);
      SetVec3(prog, "u_haze_color", haze_linear);
      gl_.Uniform1f(Loc(prog, "u_haze_per_m"), ortho ? 0.0f : lighting_.haze_per_m);
      SetVec3(prog, "u_camera_world", T_world_camera.translation().cast<float>());
      gl_.Uniform1i(Loc(prog, "u_orthographic"), ortho ? 1 : 0);
      SetVec3(prog, "u_view_dir_world", T_world_camera.linear().col(2).cast<float>());
    };
    gl_.ActiveTexture(GL_TEXTURE1);
    gl_.BindTexture(GL_TEXTURE_2D, shadows ? shadow_texture_ : 0);
    gl_.ActiveTexture(GL_TEXTURE2);
    gl_.BindTexture(GL_TEXTURE_2D, lightmap_texture_);
    gl_.ActiveTexture(GL_TEXTURE0);

    // Shading pass. After the pre-pass the order no longer decides what is shaded, so the draws go grouped
    // by program, then material (the order of draws_), which keeps program and uniform changes few. Decals
    // are left out of the pre-pass and come last, front to back, with depth test LESS and depth writes as
    // without it: where a decal's triangles overlap each other the first one drawn must win, as before.
    {
      std::stable_sort(visible_.begin(), visible_.end(), [&](const auto& a, const auto& b) {
        const DrawRange& da = draws_[a.second];
        const DrawRange& db = draws_[b.second];
        if (da.decal != db.decal) return !da.decal;
        if (da.decal) return false;  // decals keep their front-to-back order
        const int pa = DrawProgram(a.second);
        const int pb = DrawProgram(b.second);
        return pa != pb ? pa < pb : a.second < b.second;
      });
    }
    bool decal_depth_state = false;
    int bound_program = -1;
    int bound_material = -1;
    for (const auto& [dist, index] : visible_) {
      const DrawRange& d = draws_[index];
      const uint32_t lamps = ShadedLamps(index);
      const int pi = DrawProgram(index);
      const GLuint prog = SceneProgram(pi);
      if (pi != bound_program) {
        gl_.UseProgram(prog);
        if (program_frame_[pi] != frame_) {
          set_frame_uniforms(prog);
          program_frame_[pi] = frame_;
        }
        bound_program = pi;
        bound_material = -1;
      }
      if (d.material != bound_material) {
        const RenderMaterial& m = materials_[d.material];
        const bool textured = m.texture >= 0;
        gl_.Uniform1i(Loc(prog, "u_has_texture"), textured ? 1 : 0);
        gl_.BindTexture(GL_TEXTURE_2D, textured ? textures_[m.texture] : 0);
        gl_.Uniform3f(Loc(prog, "u_base_color"), m.base_color.x(), m.base_color.y(), m.base_color.z());
        gl_.Uniform1f(Loc(prog, "u_roughness"), std::clamp(m.roughness, 0.0f, 1.0f));
        gl_.Uniform1f(Loc(prog, "u_specular"), std::max(m.specular, 0.0f));
        const Eigen::Vector3f emissive =
            m.emissive_daylight ? Eigen::Vector3f(m.emissive.cwiseProduct(lighting_.sun_color))
                                : Eigen::Vector3f(m.emissive * std::max(lighting_.lamp_emission, 0.0f));
        gl_.Uniform3f(Loc(prog, "u_emissive"), emissive.x(), emissive.y(), emissive.z());
        bound_material = d.material;
      }
      if (lamps != program_lamps_[pi]) {
        UploadLights(prog, lamps);
        program_lamps_[pi] = lamps;
      }
      if (d.decal && !decal_depth_state) {
        gl_.DepthFunc(GL_LESS);
        gl_.DepthMask(GL_TRUE);
        decal_depth_state = true;
      }
      Draw(d, eye, ortho, cull_state, decal_state);
    }
    gl_.Disable(GL_POLYGON_OFFSET_FILL);
    BindVao(0);

    // Sky (perspective only; an overview looks at the ground).
    // After the scene, on the far plane with depth test LEQUAL: early depth rejection skips every pixel the
    // scene covers. That rejection still walks every 4x4 block of the image (about 4 % of an office frame, where
    // no sky shows through the ceiling and the window views), so when the last frame showed no sky and depth is
    // read back, the sky is left out and drawn afterwards only if the depth shows it is needed (exact either way).
    const bool sky_in_frame = !ortho && (sky_seen_ || !options.depth);
    if (sky_in_frame) DrawSky(camera, T_world_camera, to_sun);
    gl_.DepthMask(GL_TRUE);

    RenderOutput out;
    out.width_px = camera.width_px;
    out.height_px = camera.height_px;
    const std::size_t pixels = static_cast<std::size_t>(camera.width_px) * camera.height_px;
    if (options.depth) {
      out.depth_m.resize(pixels);
      gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
      gl_.ReadPixels(0, 0, camera.width_px, camera.height_px, GL_RED, GL_FLOAT, out.depth_m.data());
      if (!ortho) {
        // Sky pixels: where nothing was drawn the depth target keeps its clear value 0 (scene depths are >= near).
        std::size_t sky = 0;
        for (const float z : out.depth_m) sky += z == 0.0f ? 1 : 0;
        sky_seen_ = sky > 0;
        if (sky_seen_ && !sky_in_frame) {
          gl_.DepthMask(GL_FALSE);
          DrawSky(camera, T_world_camera, to_sun);
          gl_.DepthMask(GL_TRUE);
        }
      }
    }
    if (options.color) {
      // RGBA is the framebuffer's native layout and reads back on Mesa's fast path; packing to RGB here is
      // cheaper than GL's generic conversion.
      rgba_scratch_.resize(pixels * 4);
      gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
      gl_.ReadPixels(0, 0, camera.width_px, camera.height_px, GL_RGBA, GL_UNSIGNED_BYTE, rgba_scratch_.data());
      out.rgb.resize(pixels * 3);
      const uint8_t* src = rgba_scratch_.data();
      uint8_t* dst = out.rgb.data();
      for (std::size_t i = 0; i < pixels; ++i, src += 4, dst += 3) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
      }
    }
    if (!options.color && !options.depth) gl_.Finish();
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    CheckGl("render");
    return out;
  }

 private:
  GLint Loc(GLuint program, const char* name) const { return gl_.GetUniformLocation(program, name); }
  void SetVec3(GLuint program, const char* name, const Eigen::Vector3f& v) const {
    gl_.Uniform3f(Loc(program, name), v.x(), v.y(), v.z());
  }

  // The sky pass: a full-screen triangle on the far plane, depth test LEQUAL without depth writes, so it fills
  // only the pixels the scene left clear (colour, and depth 0).
  void DrawSky(const CameraModel& camera, const Eigen::Isometry3d& T_world_camera, const Eigen::Vector3f& to_sun) {
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LEQUAL);
    gl_.DepthMask(GL_FALSE);
    gl_.Disable(GL_CULL_FACE);
    gl_.UseProgram(sky_program_);
    Eigen::Matrix3d K_inv = Eigen::Matrix3d::Identity();
    K_inv(0, 0) = 1.0 / camera.fx_px;
    K_inv(1, 1) = 1.0 / camera.fy_px;
    K_inv(0, 2) = -camera.cx_px / camera.fx_px;
    K_inv(1, 2) = -camera.cy_px / camera.fy_px;
    const Eigen::Matrix3f world_from_pixel = (T_world_camera.linear() * K_inv).cast<float>();
    gl_.UniformMatrix3fv(Loc(sky_program_, "u_world_from_pixel"), 1, GL_FALSE, world_from_pixel.data());
    SetVec3(sky_program_, "u_to_sun", to_sun);
    SetVec3(sky_program_, "u_sun_color", lighting_.sun_color);
    SetVec3(sky_program_, "u_sky_zenith", lighting_.sky_zenith);
    SetVec3(sky_program_, "u_sky_horizon", lighting_.sky_horizon);
    BindVao(empty_vao_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    BindVao(0);
  }

  // Uploads an sRGB8 texture image with its mip chain to the bound texture as RGBA8 holding sqrt(linear) (gamma
  // 2, decoded by squaring in the shader), with an opaque alpha (llvmpipe fetches 4-byte texels on its fast
  // path). Lighting needs linear albedo; an sRGB texture format decodes it too, but llvmpipe's sRGB sampling
  // costs about an eighth of the office frame, and a plain UNORM8 fetch plus a square does not. The mip levels
  // are box-filtered in linear light here, as GL's sRGB mipmap generation does; bilinear filtering within a
  // level now happens on the encoded values (a grey level or so darker between contrasting texels).
  void UploadGamma2Texture(const TextureImage& img) {
    std::array<float, 256> srgb_to_linear{};
    for (int v = 0; v < 256; ++v) {
      const float c = static_cast<float>(v) / 255.0f;
      srgb_to_linear[v] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
    }
    int w = img.width_px, h = img.height_px;
    std::vector<float> level(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < level.size(); ++i) level[i] = srgb_to_linear[img.rgb[i]];
    for (int lod = 0;; ++lod) {
      rgba_scratch_.resize(static_cast<std::size_t>(w) * h * 4);
      for (std::size_t i = 0, n = static_cast<std::size_t>(w) * h; i < n; ++i) {
        for (int c = 0; c < 3; ++c) {
          const float linear = std::clamp(level[3 * i + c], 0.0f, 1.0f);
          rgba_scratch_[4 * i + c] = static_cast<uint8_t>(std::lround(255.0f * std::sqrt(linear)));
        }
        rgba_scratch_[4 * i + 3] = 255;
      }
      gl_.TexImage2D(GL_TEXTURE_2D, lod, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba_scratch_.data());
      if (w == 1 && h == 1) break;
      const int w2 = std::max(1, w / 2), h2 = std::max(1, h / 2);
      std::vector<float> next(static_cast<std::size_t>(w2) * h2 * 3);
      for (int y = 0; y < h2; ++y) {
        for (int x = 0; x < w2; ++x) {
          const int xs[2] = {std::min(2 * x, w - 1), std::min(2 * x + 1, w - 1)};
          const int ys[2] = {std::min(2 * y, h - 1), std::min(2 * y + 1, h - 1)};
          for (int c = 0; c < 3; ++c) {
            float sum = 0.0f;
            for (int yy : ys) {
              for (int xx : xs) sum += level[3 * (static_cast<std::size_t>(yy) * w + xx) + c];
            }
            next[3 * (static_cast<std::size_t>(y) * w2 + x) + c] = 0.25f * sum;
          }
        }
      }
      level = std::move(next);
      w = w2;
      h = h2;
    }
  }

  // Sets the draw's face culling and decal offset (cached in cull_state / decal_state) and draws its
  // triangles, or its coarser LOD when the camera (at eye_world) is far enough from the draw's LOD box
  // (perspective only).
  void Draw(const DrawRange& d, const Eigen::Vector3d& eye_world, bool ortho, int& cull_state, int& decal_state) const {
    const int want_cull = d.double_sided ? 0 : 1;
    if (want_cull != cull_state) {
      want_cull ? gl_.Enable(GL_CULL_FACE) : gl_.Disable(GL_CULL_FACE);
      cull_state = want_cull;
    }
    const int want_decal = d.decal ? 1 : 0;
    if (want_decal != decal_state) {
      if (want_decal) {
        gl_.Enable(GL_POLYGON_OFFSET_FILL);
        gl_.PolygonOffset(-2.0f, -4.0f);
      } else {
        gl_.Disable(GL_POLYGON_OFFSET_FILL);
      }
      decal_state = want_decal;
    }
    GLsizei count = d.index_count;
    std::size_t offset = d.index_offset_bytes;
    if (!ortho && !d.lods.empty()) {
      const double lod_dist2 = d.lod_bounds_world.squaredExteriorDistance(eye_world);
      for (const LodRange& lod : d.lods) {
        if (lod_dist2 < lod.min_distance_m * lod.min_distance_m) break;
        count = lod.index_count;
        offset = lod.index_offset_bytes;
      }
    }
    // The lightmapped buffer holds the draw's index lists in the same layout, from baked_offset_bytes.
    BindVao(d.baked ? baked_vao_ : scene_vao_);
    if (d.baked) offset = d.baked_offset_bytes + (offset - d.index_offset_bytes);
    gl_.DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(offset));
    triangles_unflushed_ += count / 3;
    if (params_.flush_triangles > 0 && triangles_unflushed_ >= params_.flush_triangles) Flush();
  }

  // Starts rasterising what was drawn so far on llvmpipe's threads (RendererParams::flush_triangles).
  void Flush() const {
    gl_.Flush();
    triangles_unflushed_ = 0;
  }

  // variant 0: per-pixel lamps, 1: lightmapped (BAKED), 2: lightmapped without the sun's terms (SUN 0).
  static int ProgramIndex(int specular, uint32_t lamps, int variant = 0) {
    return (2 * variant + specular) * (kMaxPointLights + 1) + std::popcount(lamps);
  }

  // The scene program of draw `index` this frame: a sunless draw (while shadows are on; without them the sun
  // reaches everything) drops the sun's terms, and its highlights too unless lamps' highlights remain.
  int DrawProgram(int index) const {
    const DrawRange& d = draws_[index];
    const uint32_t lamps = ShadedLamps(index);
    if (d.baked && d.sunless && frame_shadows_) return ProgramIndex(lamps != 0 ? d.specular : 0, lamps, 2);
    return ProgramIndex(d.specular, lamps, d.baked ? 1 : 0);
  }

  // The lamps whose per-pixel terms draw `index` shades: all its lamps, or for a baked draw only those of a
  // glossy one (highlights; the diffuse light is in the lightmap).
  uint32_t ShadedLamps(int index) const {
    const DrawRange& d = draws_[index];
    if (!d.baked) return draw_lamps_[index];
    return d.specular != 0 && d.glossy ? draw_lamps_[index] : 0u;
  }

  GLuint SceneProgram(int index) {
    if (scene_programs_[index] == 0) {
      const int lamps = index % (kMaxPointLights + 1), variant = index / (kMaxPointLights + 1);
      const int specular = variant % 2, baked = variant / 2 >= 1 ? 1 : 0, sun = variant / 2 == 2 ? 0 : 1;
      const std::string fs = "#version 330 core\n#define SPECULAR " + std::to_string(specular) + "\n#define BAKED " +
                             std::to_string(baked) + "\n#define SUN " + std::to_string(sun) + "\n#define BAKED_SUN " +
                             std::to_string(params_.bake_sun_light ? 1 : 0) + "\n#define NUM_LIGHTS " +
                             std::to_string(lamps) + kSceneFragmentShader;
      scene_programs_[index] = LinkProgram(kSceneVertexShader, fs.c_str());
    }
    return scene_programs_[index];
  }

  // Which of the first kMaxPointLights lamps can light each draw (bit i: lamp i): those whose box (its room)
  // overlaps the draw's bounds and whose range reaches them. The others add exactly zero there (outside the
  // box or the range the shader's weight is 0), so leaving them out changes no pixel and saves their cost.
  void AssignLamps() {
    constexpr float kBoxSlackM = 0.05f;  // as in the shader's box test
    const int n = std::min<int>(static_cast<int>(lighting_.lights.size()), kMaxPointLights);
    draw_lamps_.assign(draws_.size(), 0u);
    for (std::size_t di = 0; di < draws_.size(); ++di) {
      Eigen::AlignedBox3d box = draws_[di].bounds_world;
      for (int i = 0; i < n; ++i) {
        const PointLight& l = lighting_.lights[i];
        Eigen::AlignedBox3d lit = box;
        if (!l.bounds_world.isEmpty()) {
          const Eigen::AlignedBox3d room(l.bounds_world.min().cast<double>() - Eigen::Vector3d::Constant(kBoxSlackM),
                                         l.bounds_world.max().cast<double>() + Eigen::Vector3d::Constant(kBoxSlackM));
          lit = lit.intersection(room);
          if (lit.isEmpty()) continue;
        }
        const double range = std::max(static_cast<double>(l.range_m), 1e-3);
        // 1 mm of slack over the range: float rounding in the shader must not light what is culled here.
        if (lit.squaredExteriorDistance(l.position_world_m.cast<double>()) > (range + 1e-3) * (range + 1e-3)) continue;
        draw_lamps_[di] |= 1u << i;
      }
    }
    lamps_dirty_ = false;
    BakeLamps();
  }

  static bool SameLamps(const std::vector<PointLight>& a, const std::vector<PointLight>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const PointLight& x = a[i];
      const PointLight& y = b[i];
      const bool boxes = x.bounds_world.isEmpty() == y.bounds_world.isEmpty() &&
                         (x.bounds_world.isEmpty() || (x.bounds_world.min() == y.bounds_world.min() &&
                                                       x.bounds_world.max() == y.bounds_world.max()));
      if (!(x.position_world_m == y.position_world_m && x.color == y.color && x.range_m == y.range_m &&
            x.direction_world == y.direction_world && x.spread == y.spread && boxes)) {
        return false;
      }
    }
    return true;
  }

  // Bakes the diffuse light of each draw's lamps (draw_lamps_) into the lightmap and uploads the lightmapped
  // copies of those draws (internal/lightmap.h), unless the lamps are those of the last bake. Double-sided
  // draws stay shaded per pixel (the lightmap holds one side's light), and so do movable ones (RenderMesh::node:
  // their light changes as they move, and the baked copy would not follow SetNodePoses).
  void BakeLamps() {
    if (baked_lights_valid_ && SameLamps(baked_lights_, lighting_.lights)) return;
    ReleaseBake();
    baked_lights_ = lighting_.lights;
    baked_lights_valid_ = true;
    if (!params_.bake_lamp_light) return;
    std::vector<internal::LightmapMeshInput> meshes;
    std::vector<int> baked_draws;
    for (std::size_t di = 0; di < draws_.size(); ++di) {
      const DrawRange& d = draws_[di];
      if (draw_lamps_[di] == 0 || d.double_sided || d.node >= 0) continue;
      internal::LightmapMeshInput m;
      m.lamp_mask = draw_lamps_[di];
      std::size_t count = static_cast<std::size_t>(d.index_count);
      for (const LodRange& lod : d.lods) count += static_cast<std::size_t>(lod.index_count);
      const std::size_t first = d.index_offset_bytes / sizeof(uint32_t);
      m.indices.assign(cpu_indices_.begin() + static_cast<std::ptrdiff_t>(first),
                       cpu_indices_.begin() + static_cast<std::ptrdiff_t>(first + count));
      meshes.push_back(std::move(m));
      baked_draws.push_back(static_cast<int>(di));
    }
    if (meshes.empty()) return;
    lightmap_ = internal::BakeLampLightmap(cpu_vertices_, meshes, lighting_.lights, kLightmapTexelsPerM);
    internal::LightmapBake& bake = lightmap_;
    std::vector<uint32_t> indices;
    for (std::size_t k = 0; k < baked_draws.size(); ++k) {
      DrawRange& d = draws_[baked_draws[k]];
      d.baked = true;
      d.lightmap_mesh = static_cast<int>(k);
      d.baked_offset_bytes = indices.size() * sizeof(uint32_t);
      indices.insert(indices.end(), bake.indices[k].begin(), bake.indices[k].end());
    }
    lightmap_scale_ = bake.scale;
    sun_baked_ = false;
    gl_.GenVertexArrays(1, &baked_vao_);
    BindVao(baked_vao_);
    gl_.GenBuffers(1, &baked_vbo_);
    gl_.GenBuffers(1, &baked_ibo_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, baked_vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bake.vertices.size() * sizeof(float)),
                   bake.vertices.data(), GL_STATIC_DRAW);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, baked_ibo_);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)),
                   indices.data(), GL_STATIC_DRAW);
    constexpr GLsizei kStride = internal::LightmapBake::kFloatsPerVertex * sizeof(float);
    for (GLuint a = 0; a < 4; ++a) {
      static constexpr int kOffset[4] = {0, 3, 6, 8};
      static constexpr int kSize[4] = {3, 3, 2, 2};
      gl_.EnableVertexAttribArray(a);
      gl_.VertexAttribPointer(a, kSize[a], GL_FLOAT, GL_FALSE, kStride,
                              reinterpret_cast<const void*>(kOffset[a] * sizeof(float)));
    }
    BindVao(0);
    gl_.GenTextures(1, &lightmap_texture_);
    gl_.BindTexture(GL_TEXTURE_2D, lightmap_texture_);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, bake.width_px, bake.height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   bake.rgba.data());
    // No mipmaps: a coarser level would mix neighbouring charts. The light varies slowly, so minifying
    // without them shows no aliasing.
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    CheckGl("lamp lightmap");
    // Kept for BakeSun (the texels' points and the image to re-upload); the vertices are on the GPU.
    bake.vertices.clear();
    bake.vertices.shrink_to_fit();
    bake.indices.clear();
    bake.indices.shrink_to_fit();
    if (!params_.bake_sun_light) lightmap_ = {};
  }

  // Bakes the sun's visibility into the lightmap's alpha (internal::BakeSunVisibility) from the current shadow
  // map, read back once per sun direction (or lamp re-bake), and re-uploads the lightmap.
  void BakeSun() {
    const int size = params_.shadow_map_px;
    std::vector<float> depth(static_cast<std::size_t>(size) * size);
    gl_.BindTexture(GL_TEXTURE_2D, shadow_texture_);
    gl_.GetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    internal::ShadowMapView map;
    map.depth = depth.data();
    map.size_px = size;
    map.shadow_from_world = shadow_from_world_;
    map.normal_offset_m = shadow_normal_offset_m_;
    internal::BakeSunVisibility(lightmap_, map);
    std::size_t meshes = 0;
    for (const DrawRange& d : draws_) meshes = std::max<std::size_t>(meshes, d.lightmap_mesh + 1);
    const std::vector<bool> reached = internal::MeshesReachedBySun(lightmap_, meshes);
    for (DrawRange& d : draws_) d.sunless = d.baked && !reached[d.lightmap_mesh];
    gl_.BindTexture(GL_TEXTURE_2D, lightmap_texture_);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, lightmap_.width_px, lightmap_.height_px, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, lightmap_.rgba.data());
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    CheckGl("sun visibility bake");
    sun_baked_ = true;
  }

  void ReleaseBake() {
    if (baked_vbo_ != 0) gl_.DeleteBuffers(1, &baked_vbo_);
    if (baked_ibo_ != 0) gl_.DeleteBuffers(1, &baked_ibo_);
    if (baked_vao_ != 0) gl_.DeleteVertexArrays(1, &baked_vao_);
    if (lightmap_texture_ != 0) gl_.DeleteTextures(1, &lightmap_texture_);
    baked_vbo_ = baked_ibo_ = baked_vao_ = lightmap_texture_ = 0;
    lightmap_ = {};
    sun_baked_ = false;
    bound_vao_ = ~0u;
    for (DrawRange& d : draws_) {
      d.baked = d.sunless = false;
      d.lightmap_mesh = -1;
    }
  }

  // glBindVertexArray, skipped when `vao` is bound already (the passes switch between the two buffers).
  void BindVao(GLuint vao) const {
    if (vao == bound_vao_) return;
    gl_.BindVertexArray(vao);
    bound_vao_ = vao;
  }

  // The lamps of `mask` (bits of the first kMaxPointLights lamps), in their order, as the uniform arrays of
  // scene program `program`.
  void UploadLights(GLuint program, uint32_t mask) const {
    constexpr float kBoxSlackM = 0.05f;
    std::array<float, 3 * kMaxPointLights> pos{}, color{}, dir{}, box_min{}, box_max{};
    std::array<float, kMaxPointLights> spread{}, inv_range2{};
    int n = 0;
    const int count = std::min<int>(static_cast<int>(lighting_.lights.size()), kMaxPointLights);
    for (int li = 0; li < count; ++li) {
      if ((mask & (1u << li)) == 0) continue;
      const int i = n++;
      const PointLight& l = lighting_.lights[li];
      const Eigen::Vector3f d = l.direction_world.norm() > 1e-6f ? l.direction_world.normalized()
                                                                 : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
      const bool bounded = !l.bounds_world.isEmpty();
      for (int c = 0; c < 3; ++c) {
        pos[3 * i + c] = l.position_world_m[c];
        color[3 * i + c] = std::max(l.color[c], 0.0f);
        dir[3 * i + c] = d[c];
        // 5 cm of slack: a wall face lying exactly on the box's side must not flicker in and out.
        box_min[3 * i + c] = bounded ? l.bounds_world.min()[c] - kBoxSlackM : -1e30f;
        box_max[3 * i + c] = bounded ? l.bounds_world.max()[c] + kBoxSlackM : 1e30f;
      }
      spread[i] = std::clamp(l.spread, 0.0f, 1.0f);
      inv_range2[i] = 1.0f / std::max(l.range_m * l.range_m, 1e-6f);
    }
    if (n == 0) return;
    gl_.Uniform3fv(Loc(program, "u_light_pos"), n, pos.data());
    gl_.Uniform3fv(Loc(program, "u_light_color"), n, color.data());
    gl_.Uniform3fv(Loc(program, "u_light_dir"), n, dir.data());
    gl_.Uniform3fv(Loc(program, "u_light_box_min"), n, box_min.data());
    gl_.Uniform3fv(Loc(program, "u_light_box_max"), n, box_max.data());
    gl_.Uniform1fv(Loc(program, "u_light_spread"), n, spread.data());
    gl_.Uniform1fv(Loc(program, "u_light_inv_range2"), n, inv_range2.data());
  }

  // The movable meshes' vertices at the current node poses, into the vertex buffer; their draws' bounds follow,
  // and the lamps are re-assigned to them.
  void UploadNodeMeshes() {
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    std::vector<float> scratch;
    for (const NodeMesh& nm : node_meshes_) {
      const Eigen::Isometry3f T = node_poses_[nm.node].cast<float>();
      scratch.resize(nm.positions_node_m.size() * 8);
      Eigen::AlignedBox3d& bounds = draws_[nm.draw].bounds_world;
      bounds.setEmpty();
      for (std::size_t v = 0; v < nm.positions_node_m.size(); ++v) {
        const Eigen::Vector3f p = T * nm.positions_node_m[v];
        const Eigen::Vector3f n = T.linear() * nm.normals_node[v];
        const Eigen::Vector2f& uv = nm.uvs[v];
        float* out = &scratch[8 * v];
        out[0] = p.x(), out[1] = p.y(), out[2] = p.z(), out[3] = n.x(), out[4] = n.y(), out[5] = n.z();
        out[6] = uv.x(), out[7] = uv.y();
        bounds.extend(p.cast<double>());
      }
      draws_[nm.draw].lod_bounds_world = bounds;
      gl_.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(nm.first_float * sizeof(float)),
                        static_cast<GLsizeiptr>(scratch.size() * sizeof(float)), scratch.data());
    }
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
    nodes_dirty_ = false;
    lamps_dirty_ = true;
    CheckGl("node mesh upload");
  }

  void CheckGl(const char* what) const {
    const GLenum err = gl_.GetError();
    if (err != GL_NO_ERROR) {
      throw std::runtime_error(std::string("GL error ") + std::to_string(err) + " during " + what);
    }
  }

  void ValidateScene(const Scene& scene) const {
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
      const TextureImage& img = scene.textures[t];
      if (img.width_px < 1 || img.height_px < 1 ||
          img.rgb.size() != static_cast<std::size_t>(img.width_px) * img.height_px * 3) {
        throw std::invalid_argument("texture " + std::to_string(t) + ": size does not match its pixel data");
      }
    }
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
      const int t = scene.materials[m].texture;
      if (t >= static_cast<int>(scene.textures.size())) {
        throw std::invalid_argument("material " + std::to_string(m) + ": texture index out of range");
      }
    }
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      const RenderMesh& m = scene.meshes[i];
      const std::string name = "mesh " + std::to_string(i);
      if (m.material < 0 || m.material >= static_cast<int>(scene.materials.size())) {
        throw std::invalid_argument(name + ": material index out of range");
      }
      if (m.node < -1 || m.node >= static_cast<int>(scene.node_poses_world.size())) {
        throw std::invalid_argument(name + ": node index out of range");
      }
      const std::size_t n = m.positions_world_m.size();
      if ((!m.normals_world.empty() && m.normals_world.size() != n) || (!m.uvs.empty() && m.uvs.size() != n)) {
        throw std::invalid_argument(name + ": normals/uvs must match the positions");
      }
      if (m.indices.size() % 3 != 0) throw std::invalid_argument(name + ": index count is not a multiple of 3");
      for (uint32_t idx : m.indices) {
        if (idx >= n) throw std::invalid_argument(name + ": index out of range");
      }
      for (const MeshLod& lod : m.lods) {
        if (lod.indices.size() % 3 != 0) throw std::invalid_argument(name + ": LOD index count is not a multiple of 3");
        for (uint32_t idx : lod.indices) {
          if (idx >= n) throw std::invalid_argument(name + ": LOD index out of range");
        }
      }
    }
  }

  // Conservative: a box is dropped only when all its corners lie outside one clip plane.
  static bool BoxInFrustum(const Eigen::AlignedBox3d& box, const Eigen::Matrix4d& clip_from_world) {
    std::array<Eigen::Vector4d, 8> c;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
      c[i] = clip_from_world * corner.homogeneous();
    }
    for (int axis = 0; axis < 3; ++axis) {
      bool all_below = true, all_above = true;
      for (const Eigen::Vector4d& p : c) {
        all_below = all_below && p[axis] < -p.w();
        all_above = all_above && p[axis] > p.w();
      }
      if (all_below || all_above) return false;
    }
    return true;
  }

  void RenderShadowMap() {
    const int size = params_.shadow_map_px;
    if (shadow_texture_ == 0) {
      gl_.GenTextures(1, &shadow_texture_);
      gl_.BindTexture(GL_TEXTURE_2D, shadow_texture_);
      gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size, size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      gl_.GenFramebuffers(1, &shadow_fbo_);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
      gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture_, 0);
      gl_.DrawBuffer(GL_NONE);
      gl_.ReadBuffer(GL_NONE);
      if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("shadow framebuffer incomplete");
      }
    }
    // Light frame: z along the light's travel, x and y span the map; the map covers the scene bounds.
    const Eigen::Vector3d z = lighting_.sun_direction_world.cast<double>().normalized();
    const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d x = helper.cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d R_light_world;
    R_light_world.row(0) = x.transpose();
    R_light_world.row(1) = y.transpose();
    R_light_world.row(2) = z.transpose();
    Eigen::AlignedBox3d light_box;
    light_box.setEmpty();
    for (int i = 0; i < 8; ++i) {
      light_box.extend(R_light_world * scene_bounds_.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    }
    const Eigen::Vector3d lo = light_box.min() - Eigen::Vector3d::Constant(1.0);
    const Eigen::Vector3d hi = light_box.max() + Eigen::Vector3d::Constant(1.0);
    Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
    for (int a = 0; a < 3; ++a) {
      ortho(a, a) = 2.0 / (hi[a] - lo[a]);
      ortho(a, 3) = -(hi[a] + lo[a]) / (hi[a] - lo[a]);
    }
    Eigen::Matrix4d light_from_world = Eigen::Matrix4d::Identity();
    light_from_world.topLeftCorner<3, 3>() = R_light_world;
    const Eigen::Matrix4d clip_from_world = ortho * light_from_world;
    Eigen::Matrix4d bias = Eigen::Matrix4d::Identity() * 0.5;
    bias(3, 3) = 1.0;
    bias.col(3).head<3>().setConstant(0.5);
    shadow_from_world_ = ToFloat(bias * clip_from_world);
    const double texel_m = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / size;
    shadow_normal_offset_m_ = static_cast<float>(1.5 * texel_m);

    gl_.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
    gl_.Viewport(0, 0, size, size);
    gl_.ClearDepth(1.0);
    gl_.Clear(GL_DEPTH_BUFFER_BIT);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.DepthMask(GL_TRUE);
    gl_.Disable(GL_CULL_FACE);
    gl_.Enable(GL_POLYGON_OFFSET_FILL);
    gl_.PolygonOffset(1.5f, 2.0f);
    gl_.UseProgram(shadow_program_);
    const Eigen::Matrix4f clip_f = ToFloat(clip_from_world);
    gl_.UniformMatrix4fv(Loc(shadow_program_, "u_clip_from_world"), 1, GL_FALSE, clip_f.data());
    BindVao(scene_vao_);
    for (const DrawRange& d : draws_) {
      if (d.decal) continue;  // decals lie on other surfaces and must not shadow them
      if (d.node >= 0) continue;  // movable: the map is drawn once per sun direction
      if (!materials_[d.material].casts_shadow) continue;
      gl_.DrawElements(GL_TRIANGLES, d.index_count, GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(d.index_offset_bytes));
    }
    BindVao(0);
    gl_.Disable(GL_POLYGON_OFFSET_FILL);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    CheckGl("shadow map");
    shadow_valid_ = true;
    sun_baked_ = false;  // the lightmap's sun visibility is of the old map
  }

  void EnsureFramebuffer(int width, int height) {
    if (fbo_ != 0 && width == fbo_width_ && height == fbo_height_) return;
    ReleaseFramebuffer();
    gl_.GenFramebuffers(1, &fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.GenRenderbuffers(3, renderbuffers_.data());
    const GLenum formats[3] = {GL_RGBA8, GL_R32F, GL_DEPTH_COMPONENT24};
    const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
    for (int i = 0; i < 3; ++i) {
      gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
      gl_.RenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, renderbuffers_[i]);
    }
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("off-screen framebuffer incomplete");
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    fbo_width_ = width;
    fbo_height_ = height;
  }

  void ReleaseFramebuffer() {
    if (fbo_ == 0) return;
    gl_.DeleteRenderbuffers(3, renderbuffers_.data());
    gl_.DeleteFramebuffers(1, &fbo_);
    fbo_ = 0;
  }

  void ReleaseScene() {
    ReleaseBake();
    baked_lights_valid_ = false;
    if (vbo_ != 0) gl_.DeleteBuffers(1, &vbo_);
    if (ibo_ != 0) gl_.DeleteBuffers(1, &ibo_);
    vbo_ = ibo_ = 0;
    if (!textures_.empty()) gl_.DeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    textures_.clear();
    draws_.clear();
    materials_.clear();
    node_meshes_.clear();
  }

  GLuint LinkProgram(const char* vertex_src, const char* fragment_src) {
    auto compile = [&](GLenum type, const char* src) {
      const GLuint s = gl_.CreateShader(type);
      gl_.ShaderSource(s, 1, &src, nullptr);
      gl_.CompileShader(s);
      GLint ok = 0;
      gl_.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
      if (!ok) {
        char log[2048] = {};
        gl_.GetShaderInfoLog(s, sizeof(log), nullptr, log);
        throw std::runtime_error(std::string("shader compile failed: ") + log);
      }
      return s;
    };
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src);
    const GLuint program = gl_.CreateProgram();
    gl_.AttachShader(program, vs);
    gl_.AttachShader(program, fs);
    gl_.LinkProgram(program);
    gl_.DeleteShader(vs);
    gl_.DeleteShader(fs);
    GLint ok = 0;
    gl_.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl_.GetProgramInfoLog(program, sizeof(log), nullptr, log);
      throw std::runtime_error(std::string("shader link failed: ") + log);
    }
    return program;
  }

  RendererParams params_;
  internal::OsmesaContext context_;
  GlApi gl_;
  // Scene programs by specular * (kMaxPointLights + 1) + lamp count, linked on first use (0: not yet); the frame
  // whose uniforms each holds and the lamp set uploaded to it.
  std::vector<GLuint> scene_programs_;
  std::vector<uint64_t> program_frame_;
  std::vector<uint32_t> program_lamps_;
  uint64_t frame_ = 0;
  GLuint sky_program_ = 0, shadow_program_ = 0, depth_program_ = 0;
  GLuint empty_vao_ = 0, scene_vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLuint fbo_ = 0;
  std::array<GLuint, 3> renderbuffers_{};
  int fbo_width_ = 0, fbo_height_ = 0;
  GLuint shadow_fbo_ = 0, shadow_texture_ = 0;
  bool shadow_valid_ = false;
  Eigen::Matrix4f shadow_from_world_ = Eigen::Matrix4f::Identity();
  float shadow_normal_offset_m_ = 0.05f;
  std::vector<GLuint> textures_;
  std::vector<RenderMaterial> materials_;
  std::vector<DrawRange> draws_;
  std::vector<uint32_t> draw_lamps_;  // per draw: the lamps that can light it (AssignLamps)
  // The scene's vertex (8 floats each) and index arrays as uploaded, for BakeLamps.
  std::vector<float> cpu_vertices_;
  std::vector<uint32_t> cpu_indices_;
  // The lamp lightmap: the lamps it was baked for, the lightmapped copies of the lit draws, the atlas.
  std::vector<PointLight> baked_lights_;
  bool baked_lights_valid_ = false;
  GLuint baked_vao_ = 0, baked_vbo_ = 0, baked_ibo_ = 0, lightmap_texture_ = 0;
  float lightmap_scale_ = 1.0f;
  internal::LightmapBake lightmap_;  // the atlas and its texels' points, for BakeSun (bake_sun_light)
  bool sun_baked_ = false;           // lightmap_'s alpha holds the current shadow map's sun visibility
  bool frame_shadows_ = false;       // the frame being drawn has sun shadows (DrawProgram)
  mutable GLuint bound_vao_ = ~0u;
  bool sky_seen_ = true;  // the last perspective frame read back with depth showed sky (Render: the sky pass)
  mutable int triangles_unflushed_ = 0;  // drawn since the last glFlush (RendererParams::flush_triangles)
  bool lamps_dirty_ = true;
  std::vector<NodeMesh> node_meshes_;           // the movable draws (RenderMesh::node >= 0)
  std::vector<Eigen::Isometry3d> node_poses_;   // T_world_node
  bool nodes_dirty_ = false;                    // node_poses_ changed since the last upload
  Eigen::AlignedBox3d scene_bounds_;
  Lighting lighting_;
  std::vector<uint8_t> rgba_scratch_;
  std::vector<std::pair<double, int>> visible_;
};

}  // namespace

std::unique_ptr<Renderer> MakeOsmesaRenderer(const RendererParams& params) {
  return std::make_unique<OsmesaRenderer>(params);
}

}  // namespace simloc::render
