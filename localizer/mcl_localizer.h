// MclLocalizer: the Localizer (localizer/localizer.h) of passive 6-DOF Monte Carlo localization. Odometry
// messages are accumulated; a laser scan triggers a filter update (motion from the odometry increment since
// the last update, then the measurement model) when the robot moved far enough, and always for the first
// scan. Between updates the estimate is carried forward by odometry. The sensing request is the fixed tilt or
// the sweep of its params (the seam the active tilt choice will replace). Hooks for later work: a pluggable
// MeasurementModel, InjectParticles, and an observer that sees the particle set after every update.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "localizer/beam_model.h"
#include "localizer/localizer.h"
#include "localizer/map.h"
#include "localizer/particle_filter.h"

namespace simloc {

struct MclParams {
  ParticleFilterParams filter;
  BeamModelParams beam;

  enum class InitMode { kTracking, kGlobal };
  InitMode init = InitMode::kTracking;
  Eigen::Isometry3d T_world_base_init = Eigen::Isometry3d::Identity();  // tracking
  double init_sigma_xy_m = 0.3;
  double init_sigma_yaw_rad = 0.087;  // 5 deg
  std::optional<MapBounds> global_region;  // global; nullopt: the whole map

  SensingRequest sensing;  // what NextRequest() answers (passive MCL: fixed tilt or sweep)

  // Update when the odometry moved this far since the last update (either) [m], [rad].
  double update_min_trans_m = 0.15;
  double update_min_rot_rad = 0.1;
  void ValidateOrThrow() const;
};

class MclLocalizer final : public Localizer {
 public:
  // Called after each update with its diagnostics, the particles (after resampling) and the estimate.
  using UpdateObserver = std::function<void(const UpdateDiagnostics&, const ParticleSet&, const PoseEstimate&)>;

  // model: nullptr means a BeamModel on `map` with params.beam.
  MclLocalizer(std::shared_ptr<const Map> map, const MclParams& params, std::unique_ptr<MeasurementModel> model = nullptr);

  void OnOdometry(const Odometry& odometry) override;
  void OnImu(const Imu& imu) override;
  void OnLaserScan(const LaserScan& scan) override;

  PoseEstimate Estimate() const override;
  SensingRequest NextRequest() const override { return params_.sensing; }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override;

  void SetMeasurementModel(std::unique_ptr<MeasurementModel> model);
  void SetUpdateObserver(UpdateObserver observer) { observer_ = std::move(observer); }
  void InjectParticles(std::span<const Particle> particles) { filter_.Inject(particles); }
  const ParticleSet& particles() const { return filter_.particles(); }
  int update_count() const { return update_index_; }

 private:
  std::shared_ptr<const Map> map_;
  MclParams params_;
  std::unique_ptr<MeasurementModel> model_;
  ParticleFilter filter_;
  UpdateObserver observer_;

  ImuAttitude imu_;
  std::optional<Odometry> latest_odometry_;
  std::optional<Eigen::Isometry3d> T_odom_base_at_update_;
  PoseEstimate estimate_at_update_;
  bool updated_once_ = false;
  int update_index_ = 0;
  std::vector<UpdateDiagnostics> diagnostics_;
};

}  // namespace simloc
