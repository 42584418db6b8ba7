// The rendering benchmark (see render_bench.h).
#include "sim/bench/render_bench.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "render/renderer.h"
#include "sim/scene/render_scene.h"
#include "sim/sensors/camera_sensor.h"

namespace simloc::sim {
namespace {

// A camera pose looking along a world path at arclength s, `height_m` above the terrain.
Eigen::Isometry3d PathView(const WorldDescription& world, const WorldPath& path, double s, double height_m,
                           double pitch_rad) {
  const Eigen::Vector2d p = path.PointAt(s);
  const Eigen::Vector2d ahead = path.PointAt(s + 2.0);
  const double yaw = std::atan2(ahead.y() - p.y(), ahead.x() - p.x());
  const double z = (world.terrain.cols >= 2 ? world.terrain.HeightAt(p.x(), p.y()) : 0.0) + height_m;
  return MakePose(p.x(), p.y(), z, 0.0, pitch_rad, yaw);
}

// CPU seconds of the calling thread alone (the one that issues the GL calls; llvmpipe's rasteriser threads are
// the rest of the process's CPU time).
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

void RenderBenchParams::ValidateOrThrow() const {
  if (width_px < 2 || height_px < 2) throw InputError("<command line>", 0, "size", "must be at least 2 x 2 pixels");
  if (frames < 1) throw InputError("<command line>", 0, "--frames", "must be >= 1");
}

RenderBenchResult RunRenderBench(const WorldDescription& world, const RenderBenchParams& params) {
  params.ValidateOrThrow();
  RenderBenchResult r;
  r.width_px = params.width_px;
  r.height_px = params.height_px;
  r.frames = params.frames;
  const auto t0 = std::chrono::steady_clock::now();
  const render::Scene scene = BuildRenderScene(world);
  for (const auto& m : scene.meshes) r.triangles += m.indices.size() / 3;
  render::RendererParams rp = params.renderer;
  rp.width_px = params.width_px;
  rp.height_px = params.height_px;
  auto renderer = render::MakeOsmesaRenderer(rp);
  renderer->SetScene(scene);
  renderer->SetLighting(RenderLightingFromWorld(world.lighting));
  r.upload_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::unique_ptr<render::Renderer> baseline;
  if (params.compare) {
    render::RendererParams bp = params.baseline;
    bp.width_px = params.width_px;
    bp.height_px = params.height_px;
    baseline = render::MakeOsmesaRenderer(bp);
    baseline->SetScene(scene);
    baseline->SetLighting(RenderLightingFromWorld(world.lighting));
  }
  CameraParams cp;
  cp.width_px = params.width_px;
  cp.height_px = params.height_px;
  const render::CameraModel cam = CameraModelFromIntrinsics(CameraIntrinsicsFromParams(cp));
  const WorldPath* path = world.FindPath(params.path);
  WorldPath fallback;
  if (path == nullptr) {
    // No route: circle the middle of the world.
    const Eigen::Vector3d c = world.Bounds().center();
    for (int i = 0; i < 16; ++i) {
      const double a = 2 * std::numbers::pi * i / 16;
      fallback.points_m.emplace_back(c.x() + 3 * std::cos(a), c.y() + 3 * std::sin(a));
    }
    fallback.closed = true;
    path = &fallback;
  }
  auto view = [&](int i) { return PathView(world, *path, 0.5 * i, 0.6, 0.05) * T_body_optical(); };
  const auto tf = std::chrono::steady_clock::now();
  renderer->Render(cam, view(0));  // builds the shadow map once
  r.first_frame_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tf).count();
  // Warm-up: every view once (llvmpipe compiles a shader variant the first time a draw needs it, which would
  // otherwise fall into the timed frames of the first case of a process).
  for (int i = 1; i < 4 + params.frames; ++i) renderer->Render(cam, view(i));
  if (baseline) {
    for (int i = 0; i < 4 + params.frames; ++i) baseline->Render(cam, view(i));
  }
  // Wall and CPU seconds of each renderer's timed frames (Render returns when the images are read back).
  double wall[2] = {0, 0}, cpu[2] = {0, 0}, main_cpu[2] = {0, 0};
  for (int i = 0; i < params.frames; ++i) {
    for (int k = 0; k < (baseline ? 2 : 1); ++k) {
      const auto t1 = std::chrono::steady_clock::now();
      const std::clock_t c1 = std::clock();
      const double m1 = ThreadCpuSeconds();
      const render::RenderOutput out = (k == 0 ? renderer : baseline)->Render(cam, view(4 + i));
      main_cpu[k] += ThreadCpuSeconds() - m1;
      cpu[k] += static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
      wall[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      if (out.rgb.empty() || out.depth_m.empty()) throw std::runtime_error("renderer returned no image");
    }
  }
  r.fps = params.frames / wall[0];
  r.ms_per_frame = 1000.0 * wall[0] / params.frames;
  r.cpu_ms_per_frame = 1000.0 * cpu[0] / params.frames;
  r.main_cpu_ms_per_frame = 1000.0 * main_cpu[0] / params.frames;
  if (baseline) {
    r.baseline_fps = params.frames / wall[1];
    r.baseline_ms_per_frame = 1000.0 * wall[1] / params.frames;
    r.baseline_cpu_ms_per_frame = 1000.0 * cpu[1] / params.frames;
    r.baseline_main_cpu_ms_per_frame = 1000.0 * main_cpu[1] / params.frames;
  }
  return r;
}

}  // namespace simloc::sim
