// ParticleSet accessors.
#include "localizer/common/particle.h"

#include "localizer/common/pose.h"

namespace simloc {

void ParticleSet::Resize(std::size_t n) {
  for (auto* v : {&x_m, &y_m, &z_m, &roll_rad, &pitch_rad, &yaw_rad, &log_weight}) v->resize(n, 0.0);
}

Particle ParticleSet::Get(std::size_t i) const {
  return Particle{x_m[i], y_m[i], z_m[i], roll_rad[i], pitch_rad[i], yaw_rad[i], log_weight[i]};
}

void ParticleSet::Set(std::size_t i, const Particle& p) {
  x_m[i] = p.x_m;
  y_m[i] = p.y_m;
  z_m[i] = p.z_m;
  roll_rad[i] = p.roll_rad;
  pitch_rad[i] = p.pitch_rad;
  yaw_rad[i] = p.yaw_rad;
  log_weight[i] = p.log_weight;
}

Eigen::Isometry3d ParticleSet::T_world_base(std::size_t i) const {
  return MakePose(x_m[i], y_m[i], z_m[i], roll_rad[i], pitch_rad[i], yaw_rad[i]);
}

}  // namespace simloc
