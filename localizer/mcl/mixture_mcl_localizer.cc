// Mixture MCL: dual samples from a pose grid scored against the scan.
#include "localizer/mcl/mixture_mcl_localizer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/weights.h"

namespace simloc {
namespace {

int64_t BinKey(double x, double y, double yaw, double bxy, double byaw) {
  const int64_t ix = static_cast<int64_t>(std::floor(x / bxy)) + (1 << 20);
  const int64_t iy = static_cast<int64_t>(std::floor(y / bxy)) + (1 << 20);
  const double a = std::remainder(yaw, 2 * std::numbers::pi) + std::numbers::pi;
  const int64_t ia = static_cast<int64_t>(std::floor(a / byaw));
  return (ix << 42) | (iy << 20) | ia;
}

}  // namespace

void MixtureParams::ValidateOrThrow() const {
  if (!(phi > 0 && phi < 1)) throw InputError("", 0, "phi", "must be in (0, 1)");
  if (!(grid_xy_m > 0)) throw InputError("", 0, "grid_xy_m", "must be > 0");
  if (!(grid_yaw_deg > 0 && grid_yaw_deg <= 180)) throw InputError("", 0, "grid_yaw_deg", "must be in (0, 180]");
  if (dual_candidates < 1) throw InputError("", 0, "dual_candidates", "must be >= 1");
  if (!(density_bin_xy_m > 0)) throw InputError("", 0, "density_bin_xy_m", "must be > 0");
  if (!(density_bin_yaw_deg > 0)) throw InputError("", 0, "density_bin_yaw_deg", "must be > 0");
  if (!(density_floor > 0)) throw InputError("", 0, "density_floor", "must be > 0");
}

MixtureMclLocalizer::MixtureMclLocalizer(std::shared_ptr<const Map> map, const MclParams& mcl, const MixtureParams& params)
    : map_(map), mcl_params_(mcl), params_(params), mcl_(map, mcl), model_(map, mcl.beam), rng_(mcl.filter.seed ^ 0x313Dull) {
  params_.ValidateOrThrow();
  const MapBounds b = mcl.global_region.value_or(map_->Bounds());
  const int n_yaw = static_cast<int>(std::lround(360.0 / params_.grid_yaw_deg));
  std::vector<Particle> cells;
  for (double x = b.min_x_m + 0.5 * params_.grid_xy_m; x < b.max_x_m; x += params_.grid_xy_m) {
    for (double y = b.min_y_m + 0.5 * params_.grid_xy_m; y < b.max_y_m; y += params_.grid_xy_m) {
      const std::vector<double> z = map_->GroundHeights(x, y);
      if (z.empty()) continue;
      for (double zk : z)
        for (int a = 0; a < n_yaw; ++a) {
          Particle p;
          p.x_m = x;
          p.y_m = y;
          p.z_m = zk;
          p.yaw_rad = WrapAngle(DegToRad(a * params_.grid_yaw_deg));
          cells.push_back(p);
        }
    }
  }
  if (cells.empty()) throw InputError("", 0, "mixture", "no drivable grid pose in the global region");
  grid_.Resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) grid_.Set(i, cells[i]);
  FollowTerrain(*map_, mcl.filter.terrain, ImuAttitude{}, grid_, rng_);
  mcl_.SetUpdateObserver([this](const UpdateDiagnostics& d, const ParticleSet& p, const PoseEstimate& e) {
    if (!observer_) return;
    UpdateDiagnostics with = d;
    if (auto it = injected_before_update_.find(d.update_index); it != injected_before_update_.end())
      with.particles_injected = it->second;
    observer_(with, p, e);
  });
}

void MixtureMclLocalizer::OnOdometry(const Odometry& odometry) {
  latest_odometry_ = odometry;
  mcl_.OnOdometry(odometry);
}

void MixtureMclLocalizer::OnImu(const Imu& imu) {
  imu_.valid = true;
  imu_.roll_rad = imu.roll_rad;
  imu_.pitch_rad = imu.pitch_rad;
  mcl_.OnImu(imu);
}

void MixtureMclLocalizer::OnLaserScan(const LaserScan& scan) {
  const int before = mcl_.update_count();
  ParticleSet prior = mcl_.particles();  // at the last update
  const Eigen::Isometry3d T_odom_prev = T_odom_base_at_update_;
  mcl_.OnLaserScan(scan);
  if (mcl_.update_count() == before) return;
  if (latest_odometry_) T_odom_base_at_update_ = latest_odometry_->T_odom_base;
  const Eigen::Isometry3d delta = T_odom_prev.inverse() * T_odom_base_at_update_;
  const int n = static_cast<int>(mcl_.particles().size());
  const int count = static_cast<int>(std::lround(params_.phi * n));
  if (count < 1) return;
  const std::vector<Particle> dual = SampleDual(scan, prior, delta, count);
  const int injected = mcl_.InjectParticles(dual);
  injected_before_update_[mcl_.update_count()] += injected;
}

std::vector<Particle> MixtureMclLocalizer::SampleDual(const LaserScan& scan, const ParticleSet& prior,
                                                      const Eigen::Isometry3d& delta, int count) {
  // Candidates: a seeded subset of the grid.
  const std::size_t m = std::min<std::size_t>(grid_.size(), static_cast<std::size_t>(params_.dual_candidates));
  ParticleSet cand;
  cand.Resize(m);
  std::uniform_int_distribution<std::size_t> pick(0, grid_.size() - 1);
  for (std::size_t i = 0; i < m; ++i) {
    Particle p = grid_.Get(m == grid_.size() ? i : pick(rng_));
    if (imu_.valid) p.roll_rad = imu_.roll_rad, p.pitch_rad = imu_.pitch_rad;
    cand.Set(i, p);
  }
  std::vector<double> ll(m);
  model_.LogLikelihoods(scan, cand, ll);
  const std::vector<double> w = NormalizedWeights(ll);
  // Systematic sampling of `count` candidates by likelihood.
  std::vector<std::size_t> chosen;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double step = 1.0 / count;
  double u = u01(rng_) * step, c = w[0];
  std::size_t i = 0;
  for (int k = 0; k < count; ++k) {
    while (u > c && i + 1 < m) c += w[++i];
    chosen.push_back(i);
    u += step;
  }
  // Predicted belief: histogram of the prior particles moved by the update's odometry.
  const double bxy = params_.density_bin_xy_m, byaw = DegToRad(params_.density_bin_yaw_deg);
  std::unordered_map<int64_t, double> hist;
  const double dyaw = std::atan2(delta.linear()(1, 0), delta.linear()(0, 0));
  const std::vector<double> pw = NormalizedWeights(prior.log_weight);
  for (std::size_t k = 0; k < prior.size(); ++k) {
    const double cy = std::cos(prior.yaw_rad[k]), sy = std::sin(prior.yaw_rad[k]);
    const double x = prior.x_m[k] + cy * delta.translation().x() - sy * delta.translation().y();
    const double y = prior.y_m[k] + sy * delta.translation().x() + cy * delta.translation().y();
    hist[BinKey(x, y, prior.yaw_rad[k] + dyaw, bxy, byaw)] += pw[k];
  }
  std::uniform_real_distribution<double> jxy(-0.5 * params_.grid_xy_m, 0.5 * params_.grid_xy_m);
  const double half_yaw = 0.5 * DegToRad(params_.grid_yaw_deg);
  std::uniform_real_distribution<double> jyaw(-half_yaw, half_yaw);
  std::vector<Particle> out;
  std::vector<double> density;
  const double floor = params_.density_floor / std::max<std::size_t>(1, prior.size());
  for (std::size_t idx : chosen) {
    Particle p = cand.Get(idx);
    p.x_m += jxy(rng_);
    p.y_m += jxy(rng_);
    p.yaw_rad = WrapAngle(p.yaw_rad + jyaw(rng_));
    const auto it = hist.find(BinKey(p.x_m, p.y_m, p.yaw_rad, bxy, byaw));
    density.push_back((it == hist.end() ? 0.0 : it->second) + floor);
    out.push_back(p);
  }
  double sum = 0;
  for (double d : density) sum += d;
  for (std::size_t k = 0; k < out.size(); ++k) out[k].log_weight = std::log(params_.phi * density[k] / sum);
  return out;
}

std::vector<UpdateDiagnostics> MixtureMclLocalizer::TakeDiagnostics() {
  std::vector<UpdateDiagnostics> d = mcl_.TakeDiagnostics();
  for (UpdateDiagnostics& u : d)
    if (auto it = injected_before_update_.find(u.update_index); it != injected_before_update_.end())
      u.particles_injected = it->second;
  return d;
}

}  // namespace simloc
