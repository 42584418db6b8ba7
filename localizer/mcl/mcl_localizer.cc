// Passive MCL localizer: message handling, update scheduling and estimate propagation.
#include "localizer/mcl/mcl_localizer.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc {
namespace {

// CPU seconds of the whole process (all threads: the measurement model's casts run in parallel).
double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

void ConvergedSwitch::ValidateOrThrow() const {
  beam.ValidateOrThrow();
  if (!(max_spread_m > 0.0) || !std::isfinite(max_spread_m))
    throw InputError("", 0, "converged.max_spread_m", "must be a finite number > 0");
}

void KidnapRecovery::ValidateOrThrow() const {
  auto fail = [](const char* key, const char* why) { throw InputError("", 0, key, why); };
  if (particles < 1 || particles > 5'000'000) fail("recovery.particles", "must be in [1, 5000000]");
  if (region && !(region->max_x_m > region->min_x_m && region->max_y_m > region->min_y_m))
    fail("recovery.region", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
  if (region && radius_m) fail("recovery.radius_m", "give either region or radius_m, not both");
  if (radius_m && !(*radius_m > 0.0 && *radius_m <= 1e4)) fail("recovery.radius_m", "must be in (0, 10000] m");
  if (beam) beam->ValidateOrThrow();
  anneal.ValidateOrThrow();
  if (!(max_spread_m > 0.0) || !std::isfinite(max_spread_m)) fail("recovery.max_spread_m", "must be a finite number > 0");
  if (max_updates < 1 || max_updates > 100000) fail("recovery.max_updates", "must be in [1, 100000]");
  if (retry_after_updates < 0 || retry_after_updates > 100000)
    fail("recovery.retry_after_updates", "must be in [0, 100000]");
}

void FieldStart::ValidateOrThrow() const {
  model.ValidateOrThrow();
  if (!(max_spread_m > 0.0) || !std::isfinite(max_spread_m))
    throw InputError("", 0, "field_start.max_spread_m", "must be a finite number > 0");
  if (max_updates < 1) throw InputError("", 0, "field_start.max_updates", "must be >= 1");
}

void MclParams::ValidateOrThrow() const {
  filter.ValidateOrThrow();
  if (recovery) recovery->ValidateOrThrow();
  beam.ValidateOrThrow();
  if (converged) converged->ValidateOrThrow();
  if (field_start) field_start->ValidateOrThrow();
  if (field) {
    field->ValidateOrThrow();
    // A model switch builds a BeamModel: with the field model for the whole run it would silently leave it.
    if (field_start) throw InputError("", 0, "field", "the field model for the whole run excludes field_start");
    if (converged) throw InputError("", 0, "field", "the field model for the whole run excludes converged");
    if (recovery && recovery->beam)
      throw InputError("", 0, "field", "the field model for the whole run excludes a recovery.beam model");
  }
  health.ValidateOrThrow();
  if (!(init_sigma_xy_m >= 0.0)) throw InputError("", 0, "init.sigma_xy_m", "must be >= 0");
  if (!(init_sigma_yaw_rad >= 0.0)) throw InputError("", 0, "init.sigma_yaw_deg", "must be >= 0");
  if (global_region && !(global_region->max_x_m > global_region->min_x_m && global_region->max_y_m > global_region->min_y_m))
    throw InputError("", 0, "init.region", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
  if (!(update_min_trans_m >= 0.0) || !(update_min_rot_rad >= 0.0))
    throw InputError("", 0, "update_min_trans_m", "update thresholds must be >= 0");
  if (max_scans_per_update < 1) throw InputError("", 0, "max_scans_per_update", "must be >= 1");
  if (min_beams_per_update < 0) throw InputError("", 0, "min_beams_per_update", "must be >= 0");
  if (update_trigger == UpdateTrigger::kSweep && max_scans_per_update < 2)
    throw InputError("", 0, "max_scans_per_update", "must be >= 2 with the sweep trigger, or the sweep is cut");
  if (sensing.sweep && !(sensing.sweep->rate_rps > 0.0))
    throw InputError("", 0, "sweep.rate_deg_s", "must be > 0");
}

MclLocalizer::MclLocalizer(std::shared_ptr<const Map> map, const MclParams& params,
                           std::unique_ptr<MeasurementModel> model)
    : map_(std::move(map)),
      params_(params),
      model_(std::move(model)),
      filter_(map_, params.filter),
      health_(params.health) {
  params_.ValidateOrThrow();
  if (!model_ && params_.field) {
    // Not own_model_: no switch (field start, converged, recovery) replaces it.
    model_ = std::make_unique<LikelihoodFieldModel>(map_, *params_.field);
  }
  if (!model_ && params_.field_start && params_.init == MclParams::InitMode::kGlobal) {
    model_ = std::make_unique<LikelihoodFieldModel>(map_, params_.field_start->model);
    own_model_ = true;
    field_start_ = true;
  }
  if (!model_) {
    model_ = std::make_unique<BeamModel>(map_, params_.beam);
    own_model_ = true;
  }
  if (params_.init == MclParams::InitMode::kTracking) {
    filter_.InitGaussian(params_.T_world_base_init, params_.init_sigma_xy_m, params_.init_sigma_yaw_rad, imu_);
  } else {
    filter_.InitUniform(params_.global_region.value_or(map_->Bounds()), imu_);
  }
  estimate_at_update_ = filter_.Estimate(0.0);
  SetSensingPolicy(MakePassivePolicy(params_.sensing));
}

void MclLocalizer::SetSensingPolicy(std::unique_ptr<SensingPolicy> policy) {
  if (!policy) return;
  policy_ = std::move(policy);
  const std::vector<double> w = filter_.Weights();
  DecideSensing(w, ClusterParticles(filter_.particles(), w, params_.filter.clustering));
}

void MclLocalizer::DecideSensing(std::span<const double> weights, std::span<const ParticleCluster> clusters) {
  const SensingContext context{filter_.particles(), weights, clusters, *map_, estimate_at_update_, update_index_ - 1,
                               model_.get()};
  policy_->Decide(context);
}

BeamFit MclLocalizer::FitAtEstimate(const BeamSet& beams) const {
  if (beams.empty() || !estimate_at_update_.valid) return {};
  const Eigen::Isometry3d& T = estimate_at_update_.T_world_base;
  const Rpy rpy = RpyFromRotation(T.linear());
  ParticleSet at;
  at.Resize(1);
  at.Set(0, Particle{T.translation().x(), T.translation().y(), T.translation().z(), rpy.roll_rad, rpy.pitch_rad,
                     rpy.yaw_rad, 0.0});
  std::vector<float> predicted(beams.size());
  model_->PredictRanges(beams, at, predicted);
  return model_->Fit(beams, predicted);
}

int MclLocalizer::CountHypotheses(std::span<const ParticleCluster> clusters) const {
  if (clusters.empty()) return 0;
  int count = 1;
  for (std::size_t c = 1; c < clusters.size(); ++c) {
    if (clusters[c].weight < params_.health.significant_cluster_weight) break;  // sorted by descending weight
    const Eigen::Vector2d d = (clusters[c].centroid_m - clusters.front().centroid_m).head<2>();
    count += d.norm() > params_.health.hypothesis_separation_m;
  }
  return count;
}

void MclLocalizer::SetMeasurementModel(std::unique_ptr<MeasurementModel> model) {
  if (!model) return;
  model_ = std::move(model);
  own_model_ = false;
  field_start_ = false;
}

void MclLocalizer::MaybeLeaveFieldStart(double spread_m) {
  if (!field_start_ || !own_model_) return;
  if (!(spread_m < params_.field_start->max_spread_m) && update_index_ < params_.field_start->max_updates) return;
  model_ = std::make_unique<BeamModel>(map_, params_.beam);
  field_start_ = false;
}

void MclLocalizer::MaybeSwitchToConvergedModel(double spread_m) {
  if (!params_.converged || converged_model_ || !own_model_ || recovering_) return;
  if (!(spread_m < params_.converged->max_spread_m)) return;
  model_ = std::make_unique<BeamModel>(map_, params_.converged->beam);
  filter_.SetAnneal(AnnealParams{});
  converged_model_ = true;
}

bool MclLocalizer::StepRecovery(EstimateStatus status, double spread_m, int hypotheses) {
  if (!params_.recovery) return false;
  const KidnapRecovery& r = *params_.recovery;
  if (recovering_) {
    ++recovery_updates_;
    const bool agree = spread_m <= r.max_spread_m && hypotheses <= 1;
    if (!agree && recovery_updates_ < r.max_updates) return false;
    // Back to tracking: the old size, the tracking model and schedule.
    filter_.ResampleTo(size_before_recovery_);
    filter_.SetMaxParticles(static_cast<int>(size_before_recovery_));
    filter_.SetAnneal(anneal_before_recovery_);
    if (own_model_ && r.beam)
      model_ = std::make_unique<BeamModel>(map_, converged_model_ ? params_.converged->beam : params_.beam);
    recovering_ = false;
    updates_since_recovery_ = 0;
    return true;
  }
  ++updates_since_recovery_;
  if (status != EstimateStatus::kLost || updates_since_recovery_ <= r.retry_after_updates) return false;
  // Lost: add the global part and search with the global start's schedule.
  size_before_recovery_ = filter_.particles().size();
  anneal_before_recovery_ = filter_.params().anneal;
  MapBounds region = r.region ? *r.region : params_.global_region.value_or(map_->Bounds());
  if (r.radius_m) {
    const Eigen::Vector3d c = estimate_at_update_.T_world_base.translation();
    region = MapBounds{c.x() - *r.radius_m, c.y() - *r.radius_m, c.x() + *r.radius_m, c.y() + *r.radius_m};
  }
  try {
    filter_.AddUniform(region, static_cast<std::size_t>(r.particles));
  } catch (const InputError&) {
    // No drivable ground in the search region (a radius square off the map): no search now, retry later.
    updates_since_recovery_ = 0;
    return false;
  }
  filter_.SetMaxParticles(static_cast<int>(filter_.particles().size()));
  filter_.SetAnneal(r.anneal);
  if (own_model_ && r.beam) model_ = std::make_unique<BeamModel>(map_, *r.beam);
  recovering_ = true;
  recovery_updates_ = 0;
  ++recoveries_started_;
  return true;
}

void MclLocalizer::OnOdometry(const Odometry& odometry) { latest_odometry_ = odometry; }

void MclLocalizer::OnImu(const Imu& imu) {
  imu_.valid = true;
  imu_.roll_rad = imu.roll_rad;
  imu_.pitch_rad = imu.pitch_rad;
}

void MclLocalizer::OnLaserScan(const LaserScan& scan) {
  // Motion is only known relative to an odometry reading, so the first update waits for one.
  if (!latest_odometry_) return;
  const Eigen::Isometry3d T_odom_now = latest_odometry_->T_odom_base;
  if (params_.update_trigger == MclParams::UpdateTrigger::kSweep) {
    // A scan of another half-sweep (or of none) completes the half-sweep of the kept scans.
    const bool sweep_done = pending_sweep_ >= 0 && scan.sweep_index != pending_sweep_ && !pending_.empty();
    if (sweep_done) Update(T_odom_now, nullptr);
    pending_sweep_ = scan.sweep_index;
    if (scan.sweep_index >= 0) {
      KeepPending(scan, T_odom_now);
      return;
    }
  }
  if (updated_once_) {
    const OdometryIncrement increment =
        DecomposeOdometry(*T_odom_base_at_update_, T_odom_now, params_.filter.motion.min_trans_for_heading_m);
    const double rot = std::abs(WrapAngle(increment.rot1_rad + increment.rot2_rad));
    const double turned = std::max(rot, std::abs(increment.rot1_rad));
    if (std::abs(increment.trans_m) < params_.update_min_trans_m && turned < params_.update_min_rot_rad) {
      KeepPending(scan, T_odom_now);
      return;
    }
  }
  Update(T_odom_now, &scan);
}

void MclLocalizer::Update(const Eigen::Isometry3d& T_odom_now, const LaserScan* trigger) {
  const double cpu_start_s = ProcessCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  if (updated_once_) {
    filter_.Predict(
        DecomposeOdometry(*T_odom_base_at_update_, T_odom_now, params_.filter.motion.min_trans_for_heading_m), imu_);
  } else {
    filter_.FollowTerrainOnly(imu_);
  }
  // The kept scans, then the trigger (or the last skipped arrival), each with its laser pose in the base frame
  // now: T_base_now_laser = T_odom_now^-1 * T_odom_then * T_base_laser.
  if (!trigger && skipped_) pending_.push_back(std::move(*skipped_));
  std::vector<LaserScan> scans;
  scans.reserve(pending_.size() + 1);
  UpdateContext context;
  context.attitude_valid = imu_.valid;
  context.roll_rad = imu_.roll_rad;
  context.pitch_rad = imu_.pitch_rad;
  const Eigen::Isometry3d T_base_now_odom = T_odom_now.inverse();
  for (PendingScan& kept : pending_) {
    scans.push_back(std::move(kept.scan));
    const Eigen::Isometry3d T_update_scan = T_base_now_odom * kept.T_odom_base;
    scans.back().T_base_laser = T_update_scan * scans.back().T_base_laser;
    context.scans.push_back({T_update_scan, kept.imu.valid, kept.imu.roll_rad, kept.imu.pitch_rad});
  }
  if (trigger) {
    scans.push_back(*trigger);
    context.scans.push_back({Eigen::Isometry3d::Identity(), imu_.valid, imu_.roll_rad, imu_.pitch_rad});
  }
  pending_.clear();
  skipped_.reset();
  pending_stride_ = 1;
  pending_arrivals_ = 0;
  BeamSet beams = model_->SelectBeams(scans, context);
  // Too few valid beams (a dead or blinded laser) are weak evidence that a few stray returns would dominate:
  // the update then scores no beams, so the particles move by odometry alone (the weights change only by what
  // prediction did to them, and resampling still follows the ESS), and the health signal sees no evidence
  // either way. d.beams == 0 marks such an update.
  if (static_cast<int>(beams.size()) < params_.min_beams_per_update) {
    const double stamp_s = beams.update_stamp_s;
    beams = BeamSet{};
    beams.update_stamp_s = stamp_s;
  }
  const CorrectionResult result = filter_.Correct(*model_, beams);
  const auto end = std::chrono::steady_clock::now();
  const double cpu_end_s = ProcessCpuSeconds();

  T_odom_base_at_update_ = T_odom_now;
  updated_once_ = true;
  estimate_at_update_ = result.estimate;
  // The health signal, from the particles after resampling and the beams at the estimate; the estimate itself
  // is left as the filter made it.
  std::vector<double> w = filter_.Weights();
  std::vector<ParticleCluster> clusters = ClusterParticles(filter_.particles(), w, params_.filter.clustering);
  HealthInput health;
  health.fit = FitAtEstimate(beams);
  health.spread_m = PlanarSpread(filter_.particles(), w);
  health.hypotheses = CountHypotheses(clusters);
  estimate_at_update_.status = health_.Update(health);
  UpdateDiagnostics d;
  d.stamp_s = scans.empty() ? 0.0 : scans.back().stamp_s;
  d.update_index = update_index_++;
  d.num_particles = static_cast<int>(filter_.particles().size());
  d.effective_sample_size = result.effective_sample_size;
  d.weight_entropy = result.weight_entropy;
  d.resampled = result.resampled;
  d.converged_model = converged_model_;
  d.wall_time_ms = std::chrono::duration<double, std::milli>(end - start).count();
  d.cpu_time_ms = 1000.0 * (cpu_end_s - cpu_start_s);
  d.status = estimate_at_update_.status;
  d.beams = health.fit.beams;
  d.mean_beam_log_likelihood = health.fit.mean_log_likelihood;
  d.expected_beam_log_likelihood = health.fit.expected_mean_log_likelihood;
  d.hit_share = health.fit.hit_share;
  d.spread_m = health.spread_m;
  d.hypotheses = health.hypotheses;
  for (std::size_t j = 0; j < beams.size(); ++j)
    if (beams.label[j] != BeamSet::kNoLabel) ++d.beams_per_class[beams.label[j]];
  // Decided after the update, with the model the next update uses; the decision (an active policy's gains)
  // goes into this update's diagnostics.
  MaybeLeaveFieldStart(health.spread_m);
  MaybeSwitchToConvergedModel(health.spread_m);
  if (StepRecovery(estimate_at_update_.status, health.spread_m, health.hypotheses)) {
    w = filter_.Weights();
    clusters = ClusterParticles(filter_.particles(), w, params_.filter.clustering);
  }
  if (params_.recovery) d.recovery_search = recovering_;
  DecideSensing(w, clusters);
  policy_->AddDiagnostics(d);
  diagnostics_.push_back(d);
  if (observer_) observer_(d, filter_.particles(), estimate_at_update_);
}

void MclLocalizer::KeepPending(const LaserScan& scan, const Eigen::Isometry3d& T_odom_base) {
  const std::size_t capacity = static_cast<std::size_t>(params_.max_scans_per_update - 1);
  if (capacity == 0) return;
  if (pending_arrivals_++ % pending_stride_ != 0) {
    skipped_ = PendingScan{scan, T_odom_base, imu_};
    return;
  }
  if (pending_.size() == capacity && capacity == 1) {
    // Room for one: it keeps the oldest, the newest waits as the skipped one.
    skipped_ = PendingScan{scan, T_odom_base, imu_};
    return;
  }
  skipped_.reset();
  if (pending_.size() == capacity) {
    // Full: keep every other one and take only every other arrival from now on.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < pending_.size(); i += 2) pending_[kept++] = std::move(pending_[i]);
    pending_.resize(kept);
    pending_stride_ *= 2;
    pending_arrivals_ = 1;
  }
  pending_.push_back({scan, T_odom_base, imu_});
}

PoseEstimate MclLocalizer::Estimate() const {
  PoseEstimate e = estimate_at_update_;
  if (!updated_once_ || !latest_odometry_) return e;
  // Carry the estimate forward by the planar odometry motion since the last update, in the estimate's heading.
  const Eigen::Isometry3d T_delta = T_odom_base_at_update_->inverse() * latest_odometry_->T_odom_base;
  const double dx = T_delta.translation().x(), dy = T_delta.translation().y();
  const double dyaw = RpyFromRotation(T_delta.linear()).yaw_rad;
  Rpy rpy = RpyFromRotation(e.T_world_base.linear());
  const double c = std::cos(rpy.yaw_rad), s = std::sin(rpy.yaw_rad);
  Eigen::Vector3d t = e.T_world_base.translation();
  t.x() += c * dx - s * dy;
  t.y() += s * dx + c * dy;
  rpy.yaw_rad = WrapAngle(rpy.yaw_rad + dyaw);
  e.T_world_base = MakePose(t, rpy);
  e.stamp_s = latest_odometry_->stamp_s;
  return e;
}

std::vector<UpdateDiagnostics> MclLocalizer::TakeDiagnostics() {
  std::vector<UpdateDiagnostics> out;
  out.swap(diagnostics_);
  return out;
}

}  // namespace simloc
