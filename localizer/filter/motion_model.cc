// Odometry motion sampling and terrain following.
#include "localizer/filter/motion_model.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/parallel_loops.h"

namespace simloc {

void OdometryMotionParams::ValidateOrThrow() const {
  const double values[] = {alpha1, alpha2, alpha3, alpha4, jitter_xy_m, jitter_yaw_rad, min_trans_for_heading_m};
  const char* names[] = {"alpha1", "alpha2", "alpha3", "alpha4", "jitter_xy_m", "jitter_yaw_rad",
                         "min_trans_for_heading_m"};
  for (int i = 0; i < 7; ++i)
    if (!(values[i] >= 0.0) || !std::isfinite(values[i]))
      throw InputError("", 0, names[i], "must be a finite number >= 0, got " + std::to_string(values[i]));
}

OdometryIncrement DecomposeOdometry(const Eigen::Isometry3d& T_odom_base_prev, const Eigen::Isometry3d& T_odom_base_now,
                                    double min_trans_for_heading_m) {
  const double yaw_prev = RpyFromRotation(T_odom_base_prev.linear()).yaw_rad;
  const double yaw_now = RpyFromRotation(T_odom_base_now.linear()).yaw_rad;
  const double dx = T_odom_base_now.translation().x() - T_odom_base_prev.translation().x();
  const double dy = T_odom_base_now.translation().y() - T_odom_base_prev.translation().y();
  OdometryIncrement inc;
  inc.trans_m = std::hypot(dx, dy);
  inc.rot1_rad = inc.trans_m < min_trans_for_heading_m ? 0.0 : WrapAngle(std::atan2(dy, dx) - yaw_prev);
  // Driving backwards would otherwise look like a half turn, a translation and another half turn, whose rot
  // noise would scatter the particles; keep it a (negative) translation instead.
  if (std::abs(inc.rot1_rad) > std::numbers::pi / 2) {
    inc.rot1_rad = WrapAngle(inc.rot1_rad + std::numbers::pi);
    inc.trans_m = -inc.trans_m;
  }
  inc.rot2_rad = WrapAngle(yaw_now - yaw_prev - inc.rot1_rad);
  return inc;
}

void SampleOdometryMotion(const OdometryMotionParams& params, const OdometryIncrement& inc, ParticleSet& particles,
                          std::mt19937_64& rng) {
  const double r1 = inc.rot1_rad, t = inc.trans_m, r2 = inc.rot2_rad;
  const double sd_rot1 = std::sqrt(params.alpha1 * r1 * r1 + params.alpha2 * t * t);
  const double sd_trans = std::sqrt(params.alpha3 * t * t + params.alpha4 * (r1 * r1 + r2 * r2));
  const double sd_rot2 = std::sqrt(params.alpha1 * r2 * r2 + params.alpha2 * t * t);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Sequential draws in a fixed order (six per particle: rot1, trans, rot2, jitter x, y, yaw): the result depends
  // only on the seed. Large sets draw them first, serially, and move the particles in parallel (the same
  // numbers as one serial loop, for every thread count).
  const std::size_t n = particles.size();
  const bool parallel = LoopThreads(n, 0) > 1;
  std::vector<double> draws;
  if (parallel) {
    draws.resize(6 * n);
    for (double& d : draws) d = normal(rng);
  }
  auto move = [&](std::size_t i, const double* d) {
    const double rot1 = r1 - sd_rot1 * d[0];
    const double trans = t - sd_trans * d[1];
    const double rot2 = r2 - sd_rot2 * d[2];
    const double jx = params.jitter_xy_m * d[3];
    const double jy = params.jitter_xy_m * d[4];
    const double jyaw = params.jitter_yaw_rad * d[5];
    const double heading = particles.yaw_rad[i] + rot1;
    const double planar = trans * std::cos(particles.pitch_rad[i]);
    particles.x_m[i] += planar * std::cos(heading) + jx;
    particles.y_m[i] += planar * std::sin(heading) + jy;
    particles.yaw_rad[i] = WrapAngle(particles.yaw_rad[i] + rot1 + rot2 + jyaw);
  };
  if (parallel) {
    ParallelFor(n, 0, [&](std::size_t i) { move(i, draws.data() + 6 * i); });
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    double d[6];
    for (double& v : d) v = normal(rng);
    move(i, d);
  }
}

std::optional<double> NearestSurface(const std::vector<double>& heights, double z_m) {
  std::optional<double> best;
  for (double h : heights)
    if (!best || std::abs(h - z_m) < std::abs(*best - z_m)) best = h;
  return best;
}

Eigen::Vector2d TerrainRollPitch(const Map& map, double x_m, double y_m, double z_m, double yaw_rad, double probe_m) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  auto height = [&](double along_m, double left_m) {
    const double px = x_m + along_m * c - left_m * s;
    const double py = y_m + along_m * s + left_m * c;
    return NearestSurface(map.GroundHeights(px, py), z_m);
  };
  const auto front = height(probe_m, 0), back = height(-probe_m, 0);
  const auto left = height(0, probe_m), right = height(0, -probe_m);
  // Positive pitch turns the nose down (REP-103), positive roll lifts the left side.
  const double pitch = (front && back) ? std::atan2(*back - *front, 2 * probe_m) : 0.0;
  const double roll = (left && right) ? std::atan2(*left - *right, 2 * probe_m) : 0.0;
  return {roll, pitch};
}

int FollowTerrain(const Map& map, const TerrainFollowParams& params, const ImuAttitude& imu, ParticleSet& particles,
                  std::mt19937_64& rng) {
  const bool top_surface_only = map.TopSurfaceOnly();
  const bool imu_attitude = params.use_imu_attitude && imu.valid;
  const std::size_t n = particles.size();
  // The attitude noise (roll, pitch per particle, in particle order) is drawn serially first, so the map
  // look-ups can run in parallel with the numbers of one serial loop.
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> draws;
  if (imu_attitude) {
    draws.resize(2 * n);
    for (double& d : draws) d = normal(rng);
  }
  std::vector<uint8_t> off(n, 0);
  ParallelFor(n, 0, [&](std::size_t i) {
    const auto surface = NearestSurface(map.GroundHeights(particles.x_m[i], particles.y_m[i]), particles.z_m[i]);
    if (surface && std::abs(*surface - particles.z_m[i]) <= params.max_step_m) {
      particles.z_m[i] = *surface;
    } else if (surface && top_surface_only && *surface > particles.z_m[i]) {
      // Under an overhang of a top-surface map: the ground here is unknown, so no evidence either way.
    } else {
      particles.log_weight[i] += params.off_surface_log_penalty;
      off[i] = 1;
    }
    if (imu_attitude) {
      particles.roll_rad[i] = imu.roll_rad + params.attitude_sigma_rad * draws[2 * i];
      particles.pitch_rad[i] = imu.pitch_rad + params.attitude_sigma_rad * draws[2 * i + 1];
    } else {
      const Eigen::Vector2d rp = TerrainRollPitch(map, particles.x_m[i], particles.y_m[i], particles.z_m[i],
                                                  particles.yaw_rad[i], params.normal_probe_m);
      particles.roll_rad[i] = rp.x();
      particles.pitch_rad[i] = rp.y();
    }
  });
  int off_surface = 0;
  for (uint8_t o : off) off_surface += o;
  return off_surface;
}

}  // namespace simloc
