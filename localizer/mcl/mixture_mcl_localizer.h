// MixtureMclLocalizer: Mixture MCL (Thrun, Fox, Burgard, Dellaert 2001, "Robust Monte Carlo localization for
// mobile robots") on one MclLocalizer. After every filter update a share phi of the particles is replaced by
// samples of the sensor model's dual, x ~ p(z | x) / pi(z) for the update's scan. How the dual is sampled: a
// fixed grid of poses over the drivable area (grid_xy_m, grid_yaw_deg; z and attitude by terrain following)
// is built once; per update a seeded random subset of `dual_candidates` grid poses is scored with the beam
// model against the scan, phi * N of them are drawn in proportion to their likelihood (systematic sampling)
// and jittered uniformly within their grid cell. Their importance weights are the predicted belief at the
// pose (the paper's dual weights), estimated by a histogram of the particles before the update moved by the
// update's odometry (bins density_bin_xy_m x density_bin_yaw_deg, plus a floor so no weight is 0),
// normalised among the dual samples and scaled to the share phi, as the paper mixes the two sample sets.
// Diagnostics: `particles_injected` of update k counts the dual samples injected after update k - 1.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <random>

#include "localizer/mcl/mcl_localizer.h"

namespace simloc {

struct MixtureParams {
  double phi = 0.1;              // share of dual samples per update
  double grid_xy_m = 0.25;
  double grid_yaw_deg = 15.0;
  int dual_candidates = 2000;    // grid poses scored per update
  double density_bin_xy_m = 0.5;
  double density_bin_yaw_deg = 30.0;
  double density_floor = 0.01;   // added to every bin's count before normalising
  void ValidateOrThrow() const;
};

class MixtureMclLocalizer final : public Localizer {
 public:
  MixtureMclLocalizer(std::shared_ptr<const Map> map, const MclParams& mcl, const MixtureParams& params);

  void OnOdometry(const Odometry& odometry) override;
  void OnImu(const Imu& imu) override;
  void OnLaserScan(const LaserScan& scan) override;

  PoseEstimate Estimate() const override { return mcl_.Estimate(); }
  SensingRequest NextRequest() const override { return mcl_.NextRequest(); }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override;
  void SetUpdateObserver(UpdateObserver observer) override { observer_ = std::move(observer); }

  std::size_t grid_size() const { return grid_.size(); }

 private:
  std::vector<Particle> SampleDual(const LaserScan& scan, const ParticleSet& prior,
                                   const Eigen::Isometry3d& delta, int count);

  std::shared_ptr<const Map> map_;
  MclParams mcl_params_;
  MixtureParams params_;
  MclLocalizer mcl_;
  BeamModel model_;
  ParticleSet grid_;
  std::mt19937_64 rng_;
  std::optional<Odometry> latest_odometry_;
  Eigen::Isometry3d T_odom_base_at_update_ = Eigen::Isometry3d::Identity();
  ImuAttitude imu_;
  std::map<int, int> injected_before_update_;  // update index -> dual samples injected before it
  UpdateObserver observer_;
};

}  // namespace simloc
