// Sampling of the pointed particles.
#include "localizer/mcl/pointed_particles.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {

void PointedParticleParams::ValidateOrThrow() const {
  if (shares.empty()) throw InputError("", 0, "shares", "must not be empty");
  for (double s : shares)
    if (!(s > 0)) throw InputError("", 0, "shares", "must all be > 0");
  if (!(sigma_xy_m > 0)) throw InputError("", 0, "sigma_xy_m", "must be > 0");
  if (!(radius_m > 0)) throw InputError("", 0, "radius_m", "must be > 0");
  if (!(sigma_yaw_rad >= 0)) throw InputError("", 0, "sigma_yaw_deg", "must be >= 0");
}

std::vector<Particle> SamplePointedParticles(const std::vector<PlanarPose>& poses, int count, double log_weight,
                                             const PointedParticleParams& params, std::mt19937_64& rng) {
  params.ValidateOrThrow();
  std::vector<Particle> out;
  if (count <= 0 || poses.empty()) return out;
  const std::size_t used = std::min(poses.size(), params.shares.size());
  double total = 0;
  for (std::size_t k = 0; k < used; ++k) total += params.shares[k];
  std::normal_distribution<double> n01(0.0, 1.0);
  int given = 0;
  for (std::size_t k = 0; k < used; ++k) {
    const int n = k + 1 == used ? count - given : static_cast<int>(std::lround(count * params.shares[k] / total));
    given += n;
    for (int i = 0; i < n; ++i) {
      double dx, dy;
      do {
        dx = params.sigma_xy_m * n01(rng);
        dy = params.sigma_xy_m * n01(rng);
      } while (dx * dx + dy * dy > params.radius_m * params.radius_m);
      Particle p;
      p.x_m = poses[k].x_m + dx;
      p.y_m = poses[k].y_m + dy;
      p.z_m = poses[k].z_m;
      p.yaw_rad = std::remainder(poses[k].yaw_rad + params.sigma_yaw_rad * n01(rng), 2.0 * std::numbers::pi);
      p.log_weight = log_weight;
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace simloc
