// COAG Table I engine and the Fig. 9 picture (see coag_table.h).
#include "sim/coag/coag_table.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/motion_model.h"
#include "localizer/map/elevation_map.h"
#include "localizer/models/beam_model.h"
#include "sim/sensors/laser_scanner.h"
#include "sim/sensors/pan_tilt_unit.h"

namespace simloc::sim {
namespace {

CoagErrorStats Stats(std::vector<double> errors, const CoagTableParams& p) {
  CoagErrorStats s;
  s.beams = static_cast<long>(errors.size());
  s.histogram.assign(p.histogram_bins, 0);
  if (errors.empty()) return s;
  double sum = 0;
  for (double e : errors) {
    sum += e;
    const int bin = std::min(p.histogram_bins - 1, static_cast<int>(e / p.histogram_bin_m));
    ++s.histogram[bin];
  }
  s.mean_abs_m = sum / errors.size();
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  s.median_abs_m = errors[errors.size() / 2];
  return s;
}

// The predicted range of each beam from the true pose (untruncated casts to the max range).
std::vector<float> Predict(const Map& reference, const BeamSet& beams, const Eigen::Isometry3d& T_world_base,
                           double max_range_m) {
  BeamModelParams bp = CoagBeamModelParams();
  bp.max_range_m = max_range_m;
  bp.truncate_sigmas = 0.0;
  bp.threads = 1;
  const BeamModel model(std::shared_ptr<const Map>(&reference, [](const Map*) {}), bp);
  const Rpy rpy = RpyFromRotation(T_world_base.linear());
  ParticleSet at;
  at.Resize(1);
  at.Set(0, Particle{T_world_base.translation().x(), T_world_base.translation().y(), T_world_base.translation().z(),
                     rpy.roll_rad, rpy.pitch_rad, rpy.yaw_rad, 0.0});
  std::vector<float> predicted(beams.size());
  if (!beams.empty()) model.PredictRanges(beams, at, predicted);
  return predicted;
}

}  // namespace

void CoagTableParams::ValidateOrThrow() const {
  if (poses < 1) throw InputError("", 0, "poses", "must be >= 1");
  if (!(tilt_step_rad > 0.0)) throw InputError("", 0, "tilt_step", "must be > 0");
  if (tilt_from_rad == tilt_to_rad) throw InputError("", 0, "tilt", "the sweep must span an angle");
  if (!(max_range_m > 0.0)) throw InputError("", 0, "max_range_m", "must be > 0");
  if (!(histogram_bin_m > 0.0) || histogram_bins < 1) throw InputError("", 0, "histogram", "bins must be > 0");
  coag.ValidateOrThrow();
}

std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> RandomTerrainPoses(
    const WorldRaycaster& caster, const Map& ground, int count, uint64_t seed, double clearance_m) {
  const WorldDescription& world = caster.world();
  const Heightfield& terrain = world.terrain;
  // Rays from the base's vertical axis at the chassis and laser heights, 16 headings.
  auto fits = [&](double x, double y, double h) {
    if (clearance_m <= 0) return true;
    for (double above : {0.15, 0.5, 0.9})
      for (int k = 0; k < 16; ++k) {
        const double a = k * M_PI / 8;
        const Eigen::Vector3d o(x, y, h + above), d(std::cos(a), std::sin(a), 0.0);
        if (const auto hit = caster.CastFirst(o, d, clearance_m); hit && hit->shape >= 0) return false;
      }
    return true;
  };
  if (terrain.cols < 2 || terrain.rows < 2) throw InputError("<world>", 0, "terrain", "the world has no terrain");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(terrain.origin_x_m, terrain.max_x_m()), uy(terrain.origin_y_m, terrain.max_y_m()),
      uyaw(-M_PI, M_PI);
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> poses;
  for (long attempt = 0; static_cast<int>(poses.size()) < count; ++attempt) {
    if (attempt > 1000L * count + 10000) throw InputError("<map>", 0, "", "the map has almost no drivable terrain");
    const double x = ux(rng), y = uy(rng), yaw = uyaw(rng);
    const double h_terrain = terrain.HeightAt(x, y);
    bool on_terrain = false;
    for (double h : ground.GroundHeights(x, y)) on_terrain = on_terrain || std::abs(h - h_terrain) < 0.15;
    if (!on_terrain || !fits(x, y, h_terrain)) continue;
    const Eigen::Vector2d rp = TerrainRollPitch(ground, x, y, h_terrain, yaw, 0.25);
    poses.push_back(MakePose(x, y, h_terrain, rp.x(), rp.y(), yaw));
  }
  return poses;
}

Eigen::Isometry3d TerrainPose(const WorldDescription& world, const Map& ground, double x_m, double y_m, double yaw_rad) {
  const double h_terrain = world.terrain.HeightAt(x_m, y_m);
  const Eigen::Vector2d rp = TerrainRollPitch(ground, x_m, y_m, h_terrain, yaw_rad, 0.25);
  return MakePose(x_m, y_m, h_terrain, rp.x(), rp.y(), yaw_rad);
}

StandingSweep SimulateStandingSweep(const WorldRaycaster& world, const RobotDescription& robot,
                                    const Eigen::Isometry3d& T_world_base, const CoagTableParams& params,
                                    uint64_t seed) {
  LaserParams laser = robot.laser;
  laser.max_range_m = params.max_range_m;
  LaserScanner scanner(laser, seed, 1);
  StandingSweep out;
  const Rpy rpy = RpyFromRotation(T_world_base.linear());
  out.context.attitude_valid = true;
  out.context.roll_rad = rpy.roll_rad;
  out.context.pitch_rad = rpy.pitch_rad;
  const double dir = params.tilt_to_rad < params.tilt_from_rad ? -1.0 : 1.0;
  const int n = static_cast<int>(std::floor(std::abs(params.tilt_to_rad - params.tilt_from_rad) / params.tilt_step_rad + 1e-9)) + 1;
  for (int s = 0; s < n; ++s) {
    const double tilt = params.tilt_from_rad + dir * s * params.tilt_step_rad;
    LaserPoseAtScan pose;
    pose.T_world_base = T_world_base;
    pose.T_base_laser_true = pose.T_base_laser_measured = LaserPoseInBase(robot.pan_tilt, tilt, 0.0);
    pose.tilt_encoder_rad = tilt;
    pose.sweep_index = 0;
    out.scans.push_back(scanner.Scan(world, s / laser.rate_hz, pose));
    out.context.scans.push_back({Eigen::Isometry3d::Identity(), true, rpy.roll_rad, rpy.pitch_rad});
  }
  return out;
}

namespace {

// The beams of Table I at one pose: every feature (label = class) and the returns of the fixed-tilt scan
// (label -1), with measured and predicted ranges; with `detail`, what each hit in the world and in the map.
std::vector<CoagBeamRecord> PoseBeams(const WorldRaycaster& world, const RobotDescription& robot, const Map& reference,
                                      const Eigen::Isometry3d& T_world_base, const CoagTableParams& params,
                                      uint64_t seed, bool detail, long* points) {
  const StandingSweep sweep = SimulateStandingSweep(world, robot, T_world_base, params, seed);
  const CoagSweepResult result = ClassifySweep(sweep.scans, sweep.context, params.coag);
  if (points) *points = static_cast<long>(result.sweep.points.size());
  // Unclassified: the returns of the fixed 0 deg scan (the first of the sweep when it starts there).
  const LaserScan& level = sweep.scans.front();
  const BeamSet fan = BeamSetFromScans(std::span<const LaserScan>(&level, 1));
  BeamSet returns;
  returns.max_range_m = fan.max_range_m;
  returns.T_base_laser = fan.T_base_laser;
  for (std::size_t j = 0; j < fan.size(); ++j) {
    if (fan.no_return[j] || fan.range_m[j] < params.coag.min_range_m) continue;
    returns.direction_laser.push_back(fan.direction_laser[j]);
    returns.origin_base_m.push_back(fan.origin_base_m[j]);
    returns.direction_base.push_back(fan.direction_base[j]);
    returns.range_m.push_back(fan.range_m[j]);
    returns.no_return.push_back(0);
    returns.label.push_back(BeamSet::kNoLabel);
    returns.stamp_s.push_back(fan.stamp_s[j]);
    returns.scan.push_back(0);
  }
  std::vector<CoagBeamRecord> out;
  auto add = [&](const BeamSet& beams, bool classified) {
    const std::vector<float> predicted = Predict(reference, beams, T_world_base, params.max_range_m);
    for (std::size_t j = 0; j < beams.size(); ++j) {
      CoagBeamRecord b;
      b.cls = classified ? beams.label[j] : -1;
      b.scan = classified ? result.sweep.points[result.features[j].beam_point].scan : 0;
      b.measured_m = beams.range_m[j];
      b.predicted_m = predicted[j];
      if (detail) {
        const Eigen::Isometry3d T_world_laser = T_world_base * beams.T_base_laser[beams.scan[j]];
        b.origin_world = T_world_laser.translation();
        b.direction_world = (T_world_laser.linear() * beams.direction_laser[j]).normalized();
        const auto hit = world.CastFirst(b.origin_world, b.direction_world, params.max_range_m + 1.0);
        b.world_kind = !hit ? "none" : hit->shape < 0 ? "terrain" : world.world().objects[world.world().shapes[hit->shape].object].kind;
        if (const auto* elevation = dynamic_cast<const ElevationMap*>(&reference); elevation && b.predicted_m < params.max_range_m) {
          // Just inside the face the predicted ray entered.
          const Eigen::Vector3d p = b.origin_world + (b.predicted_m + 1e-4) * b.direction_world;
          if (const auto cell = elevation->grid().CellOf(p.x(), p.y())) {
            b.map_cell_i = cell->first;
            b.map_cell_j = cell->second;
            b.map_cell_height_m = elevation->HeightAt(cell->first, cell->second);
          }
        }
      }
      out.push_back(b);
    }
  };
  add(result.beams, true);
  add(returns, false);
  return out;
}

}  // namespace

std::vector<CoagBeamRecord> DumpCoagBeams(const WorldRaycaster& world, const RobotDescription& robot, const Map& ground,
                                          const Map& reference, const CoagTableParams& params, int first, int count,
                                          const std::optional<Eigen::Isometry3d>& at) {
  params.ValidateOrThrow();
  if (at) {
    std::vector<CoagBeamRecord> out = PoseBeams(world, robot, reference, *at, params, params.seed * 1000003ull, true, nullptr);
    for (CoagBeamRecord& b : out) b.pose = 0;
    return out;
  }
  const auto poses = RandomTerrainPoses(world, ground, first + count, params.seed);
  std::vector<CoagBeamRecord> out;
  for (int i = first; i < first + count; ++i)
    for (CoagBeamRecord b : PoseBeams(world, robot, reference, poses[i], params, params.seed * 1000003ull + i, true, nullptr)) {
      b.pose = i;
      out.push_back(b);
    }
  return out;
}

CoagTableResult RunCoagTable(const WorldRaycaster& world, const RobotDescription& robot, const Map& ground,
                             const Map& reference, const CoagTableParams& params) {
  params.ValidateOrThrow();
  const auto poses = RandomTerrainPoses(world, ground, params.poses, params.seed);
  struct PoseErrors {
    std::array<std::vector<double>, kNumCoagClasses> per_class;
    std::vector<double> unclassified;
    long points = 0;
  };
  std::vector<PoseErrors> per_pose(poses.size());
  const int threads = params.threads > 0 ? params.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
  for (long i = 0; i < static_cast<long>(poses.size()); ++i) {
    PoseErrors& e = per_pose[i];
    for (const CoagBeamRecord& b :
         PoseBeams(world, robot, reference, poses[i], params, params.seed * 1000003ull + i, false, &e.points)) {
      const double error = std::abs(b.measured_m - b.predicted_m);
      if (b.cls < 0) e.unclassified.push_back(error);
      else e.per_class[b.cls].push_back(error);
    }
  }
  CoagTableResult r;
  r.poses = static_cast<int>(poses.size());
  std::array<std::vector<double>, kNumCoagClasses> per_class;
  std::vector<double> unclassified;
  for (const PoseErrors& e : per_pose) {
    r.sweep_points += e.points;
    for (int k = 0; k < kNumCoagClasses; ++k) per_class[k].insert(per_class[k].end(), e.per_class[k].begin(), e.per_class[k].end());
    unclassified.insert(unclassified.end(), e.unclassified.begin(), e.unclassified.end());
  }
  auto join = [&](std::initializer_list<CoagClass> classes) {
    std::vector<double> out;
    for (CoagClass c : classes) out.insert(out.end(), per_class[int(c)].begin(), per_class[int(c)].end());
    return out;
  };
  long features = 0;
  for (int k = 0; k < kNumCoagClasses; ++k) features += static_cast<long>(per_class[k].size());
  for (int k = 0; k < kNumCoagClasses; ++k) {
    r.share[k] = features ? double(per_class[k].size()) / features : 0.0;
    r.per_class[k] = Stats(per_class[k], params);
  }
  using C = CoagClass;
  r.co_pco = Stats(join({C::kCO, C::kPCO}), params);
  r.all = Stats(join({C::kCO, C::kPCO, C::kNCO, C::kUN}), params);
  r.nco_un = Stats(join({C::kNCO, C::kUN}), params);
  r.unclassified = Stats(std::move(unclassified), params);
  return r;
}

void WriteCoagSweepPicture(const Map& reference, const Eigen::Isometry3d& T_world_base, const CoagSweepResult& sweep,
                           double half_width_m, const std::filesystem::path& png) {
  constexpr double kPixelM = 0.1;
  const int size = static_cast<int>(std::ceil(2 * half_width_m / kPixelM));
  const Eigen::Vector3d c = T_world_base.translation();
  const double x0 = c.x() - half_width_m, y1 = c.y() + half_width_m;
  // Heights in grey, from the lowest to the highest in view.
  std::vector<double> h(static_cast<std::size_t>(size) * size, std::nan(""));
  double lo = 1e9, hi = -1e9;
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const std::vector<double> g = reference.GroundHeights(x0 + (u + 0.5) * kPixelM, y1 - (v + 0.5) * kPixelM);
      if (g.empty()) continue;
      const double top = *std::max_element(g.begin(), g.end());
      h[static_cast<std::size_t>(v) * size + u] = top;
      lo = std::min(lo, top);
      hi = std::max(hi, top);
    }
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(60, 30, 30));
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const double z = h[static_cast<std::size_t>(v) * size + u];
      if (std::isnan(z)) continue;
      const int g = static_cast<int>(40 + 190 * (z - lo) / std::max(1e-6, hi - lo));
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(g, g, g);
    }
  // Level frame -> world: the base's heading and position.
  const double yaw = RpyFromRotation(T_world_base.linear()).yaw_rad;
  auto to_px = [&](const Eigen::Vector3d& p_level) {
    const double x = c.x() + std::cos(yaw) * p_level.x() - std::sin(yaw) * p_level.y();
    const double y = c.y() + std::sin(yaw) * p_level.x() + std::cos(yaw) * p_level.y();
    return cv::Point(static_cast<int>((x - x0) / kPixelM), static_cast<int>((y1 - y) / kPixelM));
  };
  for (const SweepPoint& p : sweep.sweep.points) cv::circle(img, to_px(p.p_level_m), 1, cv::Scalar(90, 60, 40), cv::FILLED);
  const cv::Scalar colours[kNumCoagClasses] = {cv::Scalar(40, 200, 40), cv::Scalar(230, 120, 30), cv::Scalar(40, 40, 230),
                                               cv::Scalar(30, 220, 230)};  // BGR: CO green, PCO blue, NCO red, UN yellow
  for (const CoagFeature& f : sweep.features)
    cv::circle(img, to_px(sweep.sweep.points[f.point].p_level_m), 4, colours[int(f.cls)], cv::FILLED);
  const cv::Point o = to_px(Eigen::Vector3d::Zero());
  const cv::Point tip(o.x + static_cast<int>(12 * std::cos(yaw)), o.y - static_cast<int>(12 * std::sin(yaw)));
  cv::arrowedLine(img, o, tip, cv::Scalar(255, 255, 255), 2);
  const char* names[kNumCoagClasses] = {"CO", "PCO", "NCO", "UN"};
  for (int k = 0; k < kNumCoagClasses; ++k) {
    cv::circle(img, cv::Point(12, 14 + 18 * k), 5, colours[k], cv::FILLED);
    cv::putText(img, names[k], cv::Point(22, 19 + 18 * k), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
  }
  if (!cv::imwrite(png.string(), img)) throw InputError(png.string(), 0, "", "cannot write the picture");
}

}  // namespace simloc::sim
