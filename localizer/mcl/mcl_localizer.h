// MclLocalizer: the Localizer (localizer/localizer.h) of passive 6-DOF Monte Carlo localization. Odometry
// messages are accumulated; a laser scan triggers a filter update (motion from the odometry increment since
// the last update, then the measurement model on this scan and those kept since the last update) when the
// robot moved far enough, and always for the first scan. Between updates the estimate is carried forward by odometry. The sensing request is the fixed tilt or
// the sweep of its params (the seam the active tilt choice will replace). Hooks for later work: a pluggable
// MeasurementModel, InjectParticles, and an observer that sees the particle set after every update.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "localizer/models/beam_model.h"
#include "localizer/common/localizer.h"
#include "localizer/map/map.h"
#include "localizer/filter/particle_filter.h"

namespace simloc {

// Global localization needs a tempered, wide model so that the first scans keep many hypotheses; once the
// particles agree, that width only blurs the estimate and keeps a tail of particles beyond 1 m. When the
// weighted spread of all particles falls below max_spread_m, the localizer switches (once) to `beam`, by
// default the sharp tracking model, and stops annealing.
struct ConvergedSwitch {
  BeamModelParams beam;       // the model from then on
  double max_spread_m = 0.5;  // sqrt of the largest eigenvalue of the particles' weighted x-y covariance
  void ValidateOrThrow() const;
};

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

  std::optional<ConvergedSwitch> converged;  // nullopt: the model of `beam` throughout

  // Update when the odometry moved this far since the last update (either) [m], [rad].
  double update_min_trans_m = 0.15;
  double update_min_rot_rad = 0.1;
  // > 1: scans that arrive between updates are kept (at most this many per update, the triggering one
  // included, thinned evenly when more arrive) and weighed together at the next update, each moved into the
  // update's base frame by odometry, so every tilt of a sweep counts and the scans share the beam budget.
  // 1 (default): only the scan that triggers the update, like amcl. On the fast campus and office scenarios 16
  // gave the same global results and a slightly worse tracking yaw (0.21 vs 0.16 deg): the odometry that moves
  // the older scans carries its 3 % turn error into them (docs/localizer.md).
  int max_scans_per_update = 1;
  void ValidateOrThrow() const;
};

class MclLocalizer final : public Localizer {
 public:
  // model: nullptr means a BeamModel on `map` with params.beam.
  MclLocalizer(std::shared_ptr<const Map> map, const MclParams& params, std::unique_ptr<MeasurementModel> model = nullptr);

  void OnOdometry(const Odometry& odometry) override;
  void OnImu(const Imu& imu) override;
  void OnLaserScan(const LaserScan& scan) override;

  PoseEstimate Estimate() const override;
  SensingRequest NextRequest() const override { return params_.sensing; }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override;

  void SetMeasurementModel(std::unique_ptr<MeasurementModel> model);
  void SetUpdateObserver(UpdateObserver observer) override { observer_ = std::move(observer); }
  void InjectParticles(std::span<const Particle> particles) { filter_.Inject(particles); }
  const ParticleSet& particles() const { return filter_.particles(); }
  int update_count() const { return update_index_; }

 private:
  std::shared_ptr<const Map> map_;
  void KeepPending(const LaserScan& scan, const Eigen::Isometry3d& T_odom_base);
  void MaybeSwitchToConvergedModel();

  MclParams params_;
  std::unique_ptr<MeasurementModel> model_;
  ParticleFilter filter_;
  UpdateObserver observer_;

  ImuAttitude imu_;
  std::optional<Odometry> latest_odometry_;
  std::optional<Eigen::Isometry3d> T_odom_base_at_update_;
  // Scans since the last update, each with the odometry pose at its arrival; every pending_stride_-th arrival
  // is kept, and the stride doubles whenever the buffer fills, so the kept ones stay evenly spread in time.
  struct PendingScan {
    LaserScan scan;
    Eigen::Isometry3d T_odom_base;
  };
  std::vector<PendingScan> pending_;
  int pending_stride_ = 1, pending_arrivals_ = 0;
  PoseEstimate estimate_at_update_;
  bool updated_once_ = false;
  bool own_model_ = false;        // model_ is the BeamModel built from params (only that one is switched)
  bool converged_model_ = false;  // the ConvergedSwitch happened
  int update_index_ = 0;
  std::vector<UpdateDiagnostics> diagnostics_;
};

}  // namespace simloc
