// MclLocalizer: the Localizer (localizer/common/localizer.h) of 6-DOF Monte Carlo localization. Odometry
// messages are accumulated; scans trigger a filter update (motion from the odometry increment since the last
// update, then the measurement model on the beams of the scans kept since the last update) by the update
// trigger: when the robot moved far enough (and always for the first scan), or when a half-sweep of the tilt is
// complete. Between updates the estimate is carried forward by odometry. Seams for the method families: a
// MeasurementModel (what weighs the particles), a SensingPolicy (what to sense next, decided once per update;
// passive: the fixed tilt or the sweep of the params), InjectParticles (proposals with importance weights), and
// an observer that sees the particle set after every update.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "localizer/models/beam_model.h"
#include "localizer/models/likelihood_field_model.h"
#include "localizer/common/localizer.h"
#include "localizer/map/map.h"
#include "localizer/filter/particle_filter.h"
#include "localizer/mcl/estimate_health.h"
#include "localizer/mcl/sensing_policy.h"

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

// Kidnap recovery by global re-initialisation of part of the set (docs/localizer.md, "Kidnap recovery"): when
// the health signal says `lost` (EstimateHealth), `particles` more particles are drawn uniformly over the
// drivable ground of `region` and added to the lost set, every weight made equal, and the filter searches with
// the annealed, tempered model of a global start (`anneal`, `beam`). Once the grown set agrees again (spread at
// most max_spread_m, one hypothesis) or after max_updates updates, it is resampled back to its old size and the
// tracking model and schedule return. While the health says `lost` after that, a new search starts after
// retry_after_updates updates. Nothing changes while the health never says `lost`, so tracking runs are
// unaffected.
struct KidnapRecovery {
  int particles = 5000;                // added for the search
  std::optional<MapBounds> region;     // nullopt: the global init region, else the whole map
  // Instead of region: the square of this half-width around the estimate at the moment it was judged lost (a
  // kidnap within a bounded distance; the whole 195 x 146 m campus would need ~1M particles).
  std::optional<double> radius_m;
  std::optional<BeamModelParams> beam;  // the model of the search; nullopt: the tracking model
  AnnealParams anneal{true, 0.1, 10.0, 0.3};  // the search's annealing schedule (enabled)
  double max_spread_m = 0.5;
  int max_updates = 40;
  int retry_after_updates = 10;
  void ValidateOrThrow() const;
};

// A global start on the likelihood-field model (likelihood_field_model.h): the first, wide-open updates weigh
// the particles by their beams' endpoints in a distance field (one lookup per beam instead of a ray walk), until
// the weighted x-y spread of the particles is below max_spread_m or max_updates updates have used it; then the
// localizer switches (once) to the model of MclParams::beam (and later, by `converged`, to the sharp one).
struct FieldStart {
  LikelihoodFieldModelParams model;
  double max_spread_m = 2.0;
  int max_updates = 10;  // >= 1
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

  // The passive sensing policy (MakePassivePolicy): its sweep when it has one, else its tilt. The id is unused.
  SensingRequest sensing;

  std::optional<ConvergedSwitch> converged;  // nullopt: the model of `beam` throughout
  std::optional<FieldStart> field_start;      // nullopt: the model of `beam` from the first update
  // The likelihood-field model (likelihood_field_model.h) for the whole run, tracking included, instead of
  // the beam model of `beam` (amcl's default model kind). No model switch acts on it: it excludes field_start,
  // converged and a recovery with its own `beam` (ValidateOrThrow). nullopt (default): the beam model.
  std::optional<LikelihoodFieldModelParams> field;
  HealthParams health;  // PoseEstimate::status (estimate_health.h); an output only, never changes the estimate
                        // unless `recovery` acts on it
  std::optional<KidnapRecovery> recovery;  // nullopt (default): no re-initialisation

  // kMotion: update when the odometry moved far enough (update_min_*), and on the first scan. kSweep: update
  // when a half-sweep of the tilt is complete (the first scan of the next one, or of no sweep, arrives), with
  // the scans of that half-sweep; scans taken while the tilt does not sweep (sweep_index -1) update by motion.
  enum class UpdateTrigger { kMotion, kSweep };
  UpdateTrigger update_trigger = UpdateTrigger::kMotion;
  // Update when the odometry moved this far since the last update (either) [m], [rad].
  double update_min_trans_m = 0.15;
  double update_min_rot_rad = 0.1;
  // > 1: scans that arrive between updates are kept (at most this many per update, the triggering one
  // included, thinned evenly when more arrive) and weighed together at the next update, each moved into the
  // update's base frame by odometry, so every tilt of a sweep counts and the scans share the beam budget.
  // 1 (default): only the scan that triggers the update, like amcl. On the fast campus and office scenarios 16
  // gave the same global results and a slightly worse tracking yaw (0.21 vs 0.16 deg): the odometry that moves
  // the older scans carries its 3 % turn error into them (docs/localizer.md). With the sweep trigger it must be
  // >= 2: the thinning then keeps the first and the last scan of the half-sweep and spreads the rest evenly.
  int max_scans_per_update = 1;
  // An update with fewer valid beams than this (after the model's selection: dropouts and self-hits removed)
  // does no correction; the particles keep their weights and move by odometry only. The default, 10 of the
  // usual 60-beam budget, lets a half-blocked laser still correct but not a dead one.
  int min_beams_per_update = 10;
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
  SensingRequest NextRequest() const override { return policy_->NextRequest(); }
  std::vector<UpdateDiagnostics> TakeDiagnostics() override;

  void SetMeasurementModel(std::unique_ptr<MeasurementModel> model);
  // Replaces the sensing policy; it decides at once from the current particles. nullptr is ignored.
  void SetSensingPolicy(std::unique_ptr<SensingPolicy> policy);
  void SetUpdateObserver(UpdateObserver observer) override { observer_ = std::move(observer); }
  // Proposals with importance log-weights (ParticleFilter::Inject); returns how many replaced particles.
  int InjectParticles(std::span<const Particle> proposals) { return filter_.Inject(proposals); }
  const ParticleSet& particles() const { return filter_.particles(); }
  int update_count() const { return update_index_; }
  int recoveries_started() const { return recoveries_started_; }  // KidnapRecovery searches begun
  bool recovering() const { return recovering_; }

 private:
  std::shared_ptr<const Map> map_;
  void KeepPending(const LaserScan& scan, const Eigen::Isometry3d& T_odom_base);
  // The filter update on the kept scans plus `trigger` (when given; else the last arrival that the thinning
  // skipped, so a sweep keeps its last scan), all moved into the base frame at T_odom_now.
  void Update(const Eigen::Isometry3d& T_odom_now, const LaserScan* trigger);
  void DecideSensing(std::span<const double> weights, std::span<const ParticleCluster> clusters);
  // The fit of the update's beams at the estimate, with the model that weighed them.
  BeamFit FitAtEstimate(const BeamSet& beams) const;
  int CountHypotheses(std::span<const ParticleCluster> clusters) const;
  void MaybeSwitchToConvergedModel(double spread_m);
  // Kidnap recovery after the health decision of an update (KidnapRecovery); true when the set changed.
  bool StepRecovery(EstimateStatus status, double spread_m, int hypotheses);
  void MaybeLeaveFieldStart(double spread_m);

  MclParams params_;
  std::unique_ptr<MeasurementModel> model_;
  std::unique_ptr<SensingPolicy> policy_;
  ParticleFilter filter_;
  UpdateObserver observer_;
  EstimateHealth health_;

  ImuAttitude imu_;
  std::optional<Odometry> latest_odometry_;
  std::optional<Eigen::Isometry3d> T_odom_base_at_update_;
  // Scans since the last update, each with the odometry pose at its arrival; every pending_stride_-th arrival
  // is kept, and the stride doubles whenever the buffer fills, so the kept ones stay evenly spread in time.
  struct PendingScan {
    LaserScan scan;
    Eigen::Isometry3d T_odom_base;
    ImuAttitude imu;  // the IMU attitude at its arrival (UpdateContext)
  };
  std::vector<PendingScan> pending_;
  std::optional<PendingScan> skipped_;  // the latest arrival the thinning did not keep
  int pending_stride_ = 1, pending_arrivals_ = 0;
  int pending_sweep_ = -1;  // sweep_index of the kept scans (sweep trigger)
  PoseEstimate estimate_at_update_;
  bool updated_once_ = false;
  bool own_model_ = false;        // model_ is the BeamModel built from params (only that one is switched)
  bool converged_model_ = false;  // the ConvergedSwitch happened
  bool field_start_ = false;      // model_ is the FieldStart's likelihood-field model
  int update_index_ = 0;
  std::vector<UpdateDiagnostics> diagnostics_;
  bool recovering_ = false;          // a KidnapRecovery search is on
  int recovery_updates_ = 0;         // updates since the search started
  int updates_since_recovery_ = 1 << 30;  // since the last search ended
  int recoveries_started_ = 0;
  std::size_t size_before_recovery_ = 0;
  AnnealParams anneal_before_recovery_;
};

}  // namespace simloc
