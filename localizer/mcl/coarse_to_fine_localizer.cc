// The coarse-to-fine localizer.
#include "localizer/mcl/coarse_to_fine_localizer.h"

#include <cmath>
#include <stdexcept>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc {

void CoarseToFineParams::ValidateOrThrow() const {
  query.ValidateOrThrow();
  trigger.ValidateOrThrow();
  pointed.ValidateOrThrow();
  if (min_inliers < 0) throw InputError("", 0, "min_inliers", "must be >= 0");
  if (!(latency_s >= 0)) throw InputError("", 0, "latency_s", "must be >= 0");
  if (min_injected < 0) throw InputError("", 0, "min_injected", "must be >= 0");
}

CoarseToFineLocalizer::CoarseToFineLocalizer(std::shared_ptr<const Map> map, const MclParams& mcl,
                                             const CoarseToFineParams& params,
                                             std::shared_ptr<const PlaceDatabase> database)
    : params_(params), db_(std::move(database)), mcl_(std::move(map), mcl), rng_(mcl.filter.seed ^ 0xC2F0C2F0ull) {
  params_.ValidateOrThrow();
  if (!db_) throw std::invalid_argument("CoarseToFineLocalizer: database must not be null");
  auto policy = std::make_unique<ImageRequestPolicy>(MakePassivePolicy(mcl.sensing));
  policy_ = policy.get();
  mcl_.SetSensingPolicy(std::move(policy));
  mcl_.SetUpdateObserver(
      [this](const UpdateDiagnostics& d, const ParticleSet& p, const PoseEstimate& e) { OnUpdate(d, p, e); });
}

void CoarseToFineLocalizer::OnOdometry(const Odometry& odometry) {
  latest_odometry_ = odometry;
  mcl_.OnOdometry(odometry);
}

void CoarseToFineLocalizer::OnUpdate(const UpdateDiagnostics& d, const ParticleSet& particles,
                                     const PoseEstimate& estimate) {
  if (latest_odometry_) T_odom_base_at_update_ = latest_odometry_->T_odom_base;
  last_ess_ = d.effective_sample_size;
  last_n_ = d.num_particles;
  const bool low_ess = params_.trigger.ess_fraction > 0 && d.effective_sample_size < params_.trigger.ess_fraction * d.num_particles;
  const bool entropy_jump = params_.trigger.entropy_change_nats > 0 && last_entropy_ &&
                            std::abs(d.weight_entropy - *last_entropy_) > params_.trigger.entropy_change_nats;
  last_entropy_ = d.weight_entropy;
  const bool lost = d.status == EstimateStatus::kLost;
  const bool gated = !params_.trigger.while_tracking && d.status == EstimateStatus::kTracking;
  if ((low_ess || entropy_jump || lost) && !gated && !awaiting_image_ && !pending_ &&
      d.update_index - last_request_update_ >= params_.trigger.min_updates_between) {
    policy_->Arm();  // the MclLocalizer decides right after this observer
    last_request_update_ = d.update_index;
    awaiting_image_ = true;
    ++images_requested_;
  }
  if (observer_) {
    UpdateDiagnostics with = d;
    if (auto it = injected_before_update_.find(d.update_index); it != injected_before_update_.end())
      with.particles_injected = it->second;
    observer_(with, particles, estimate);
  }
}

void CoarseToFineLocalizer::OnImage(const Image& image) {
  if (!awaiting_image_) return;  // a periodic capture nobody asked for
  awaiting_image_ = false;
  const PlaceQueryResult r = QueryPlace(*db_, image, params_.query);
  std::vector<PlanarPose> poses;
  for (const PlaceCandidate& c : r.top) {
    if (c.inliers < params_.min_inliers) continue;
    const Eigen::Vector3d t = c.T_world_base.translation();
    poses.push_back({t.x(), t.y(), t.z(), RpyFromRotation(c.T_world_base.linear()).yaw_rad});
  }
  if (poses.empty()) {
    ++recognitions_failed_;
    return;
  }
  const int count = std::max(params_.min_injected, static_cast<int>(std::lround(last_n_ - last_ess_)));
  pending_ = Pending{image.stamp_s + params_.latency_s,
                     latest_odometry_ ? latest_odometry_->T_odom_base : Eigen::Isometry3d::Identity(), poses, count};
}

void CoarseToFineLocalizer::OnLaserScan(const LaserScan& scan) {
  if (pending_ && scan.stamp_s >= pending_->due_s) {
    // Image time -> last update time by odometry: T_world_base(update) = T_world_base(image) * delta.
    const Eigen::Isometry3d delta = pending_->T_odom_base_at_image.inverse() * T_odom_base_at_update_;
    const double dyaw = std::atan2(delta.linear()(1, 0), delta.linear()(0, 0));
    std::vector<PlanarPose> moved;
    for (const PlanarPose& p : pending_->poses) {
      const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
      const Eigen::Vector3d dt = delta.translation();
      moved.push_back({p.x_m + c * dt.x() - s * dt.y(), p.y_m + s * dt.x() + c * dt.y(), p.z_m, p.yaw_rad + dyaw});
    }
    const int n = static_cast<int>(mcl_.particles().size());
    const std::vector<Particle> proposals =
        SamplePointedParticles(moved, std::min(pending_->count, n), -std::log(static_cast<double>(n)), params_.pointed, rng_);
    const int injected = mcl_.InjectParticles(proposals);
    injected_before_update_[mcl_.update_count()] += injected;
    ++injections_;
    pending_.reset();
  }
  mcl_.OnLaserScan(scan);
}

std::vector<UpdateDiagnostics> CoarseToFineLocalizer::TakeDiagnostics() {
  std::vector<UpdateDiagnostics> d = mcl_.TakeDiagnostics();
  // An injection counts for the update that first weighs the injected particles.
  for (UpdateDiagnostics& u : d)
    if (auto it = injected_before_update_.find(u.update_index); it != injected_before_update_.end())
      u.particles_injected = it->second;
  return d;
}

}  // namespace simloc
