// Off-screen rendering speed: frames per second of the OSMesa renderer (colour and depth read back) on views
// along a world path, with the scene build and upload and the first frame (which builds the shadow map) timed
// apart. For `simloc bench render`; the figures are measured, never asserted.
#pragma once

#include <cstddef>
#include <string>

#include "render/renderer.h"
#include "sim/world/world_description.h"

namespace simloc::sim {

struct RenderBenchParams {
  std::string path = "main_loop";  // world path to look along; a circle round the middle when missing
  int width_px = 720, height_px = 576;
  int frames = 60;  // timed, after the first frame and a warm-up pass over all of their views; > 0
  render::RendererParams renderer;  // width, height come from the fields above; threads 2, shadow map 4096
  // Also time a second renderer with these params, frame by frame alternately with the first (same views), so
  // that the two figures see the same machine load: the ratio of a change (new path vs old path) in one run.
  bool compare = false;
  render::RendererParams baseline;
  void ValidateOrThrow() const;
};

struct RenderBenchResult {
  int width_px = 0, height_px = 0, frames = 0;
  double fps = 0, ms_per_frame = 0;
  double cpu_ms_per_frame = 0;  // process CPU time (all llvmpipe threads) per frame: load-independent cost
  // CPU time of the thread calling Render (GL calls, vertex shading, binning, read-back); the rest of
  // cpu_ms_per_frame is llvmpipe's rasteriser threads.
  double main_cpu_ms_per_frame = 0;
  std::size_t triangles = 0;
  double upload_s = 0, first_frame_s = 0;
  // With RenderBenchParams::compare: the baseline renderer's figures over the same frames.
  double baseline_fps = 0, baseline_ms_per_frame = 0, baseline_cpu_ms_per_frame = 0, baseline_main_cpu_ms_per_frame = 0;
};

// Throws std::runtime_error when the renderer returns no image.
RenderBenchResult RunRenderBench(const WorldDescription& world, const RenderBenchParams& params);

}  // namespace simloc::sim
