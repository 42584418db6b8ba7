// Beam fans from random ground poses.
#include "sim/bench/ray_fans.h"

#include <cmath>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc::sim {

void AppendFan(const Eigen::Isometry3d& T_world_sensor, std::vector<Ray>& rays) {
  const Eigen::Vector3f origin = T_world_sensor.translation().cast<float>();
  for (int b = 0; b < kFanBeams; ++b) {
    const double a = -M_PI / 2 + M_PI * b / (kFanBeams - 1);
    const Eigen::Vector3d d = T_world_sensor.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    rays.push_back({origin, d.normalized().cast<float>()});
  }
}

std::vector<Eigen::Isometry3d> RandomGroundPoses(const Map& ground, int count, uint64_t seed,
                                                 const DrivableGroundParams& drivable) {
  drivable.ValidateOrThrow();
  std::mt19937_64 rng(seed);
  const MapBounds b = ground.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uyaw(-M_PI, M_PI),
      utilt(-kFanMaxTiltRad, kFanMaxTiltRad);
  std::vector<Eigen::Isometry3d> poses;
  for (int attempt = 0; static_cast<int>(poses.size()) < count; ++attempt) {
    if (attempt > 1000 * count + 10000) throw InputError("<map>", 0, "", "the map has almost no drivable ground");
    const double x = ux(rng), y = uy(rng);
    const std::vector<double> heights = DrivableGroundHeights(ground, x, y, drivable);
    if (heights.empty()) continue;
    const double h = heights[std::uniform_int_distribution<std::size_t>(0, heights.size() - 1)(rng)];
    const double yaw = uyaw(rng), tilt = utilt(rng);
    poses.push_back(MakePose(x, y, h + kFanSensorHeightM, 0.0, tilt, yaw));
  }
  return poses;
}

}  // namespace simloc::sim
