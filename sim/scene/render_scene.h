// Render scene: the world description turned into the renderer's generic meshes, materials and textures, and
// the world's light into the renderer's. Terrain uses exactly the heightfield triangulation documented in
// sim/world_description.h (so rendered depth agrees with WorldRaycaster); primitives are tessellated with
// texture coordinates in world metres / texture_scale_m (posters are stretched once over each face); paths
// are strips draped just above the terrain. The same meshes are written by ExportScenePly (`simloc world
// export`).
#pragma once

#include <filesystem>
#include <vector>

#include "render/renderer.h"
#include "render/texture_generator.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

struct RenderSceneParams {
  int texture_px = 256;         // surface textures (one repeat)
  int poster_texture_px = 512;  // posters are seen close up and carry the features
  int terrain_chunk_cells = 32;  // terrain is split into chunks of this many cells per side for culling
  double object_tile_m = 20.0;   // shapes of one material are merged per square tile of this size
  int round_segments = 24;       // cylinder, sphere and capsule segments around the axis
  // Level of detail (perspective views): terrain chunks every 2nd / 4th sample beyond these distances, with
  // underground skirts along chunk borders that hide the cracks between levels; round shapes with
  // coarse_round_segments beyond shape_lod_distance_m. Nearer than the first distance everything is exact.
  double terrain_lod1_distance_m = 35.0;
  double terrain_lod2_distance_m = 80.0;
  double terrain_skirt_m = 1.0;
  double shape_lod_distance_m = 40.0;
  int coarse_round_segments = 8;
  double path_lift_m = 0.02;     // paths float this high over the terrain (plus a depth offset)
  double path_sample_m = 0.5;    // longest step along a path before re-sampling the terrain
};

// The world's walking people are movable meshes (render::RenderMesh::node), kPersonNodes nodes per person
// (body, legs, arms: WalkingPerson::Limb), placed as at t = 0; the renderer moves them with PeopleNodePoses.
render::Scene BuildRenderScene(const WorldDescription& world, const RenderSceneParams& params = {});

inline constexpr int kPersonNodes = 5;
// T_world_node of every node of BuildRenderScene(world) at sim time t_s (for render::Renderer::SetNodePoses).
std::vector<Eigen::Isometry3d> PeopleNodePoses(const WorldDescription& world, double t_s);

// The world's light for the renderer.
render::Lighting RenderLightingFromWorld(const Lighting& lighting);
// "Bad light" for robustness tests: a low, strongly directional warm sun, dim ambient and a dusk sky.
render::Lighting BadRenderLighting(const Lighting& lighting);

render::TextureKind RenderTextureKind(TextureKind kind);  // kNone is not a texture; do not pass it

// Binary little-endian PLY of every static triangle of the scene (movable meshes, the walking people, are left out) in the world frame, with a per-vertex colour (the
// material's mean colour, sRGB). Written to a temporary name and renamed. Throws InputError when the file
// cannot be written.
void ExportScenePly(const render::Scene& scene, const std::filesystem::path& file);

}  // namespace simloc::sim
