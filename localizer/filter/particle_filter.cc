// Particle filter core.
#include "localizer/filter/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/parallel_loops.h"
#include "localizer/filter/resampling.h"
#include "localizer/filter/weights.h"

namespace simloc {

void ParticleFilterParams::ValidateOrThrow() const {
  if (num_particles <= 0) throw InputError("", 0, "particles", "must be > 0");
  if (!(resample_ess_fraction >= 0.0 && resample_ess_fraction <= 1.0))
    throw InputError("", 0, "resample_ess_fraction", "must be in [0, 1]");
  if (max_init_attempts_per_particle <= 0) throw InputError("", 0, "max_init_attempts_per_particle", "must be > 0");
  motion.ValidateOrThrow();
  kld.ValidateOrThrow();
  anneal.ValidateOrThrow();
  clustering.ValidateOrThrow();
  if (drivable) drivable->ValidateOrThrow();
}

void AnnealParams::ValidateOrThrow() const {
  if (!(min_gain > 0.0 && min_gain <= 1000.0)) throw InputError("", 0, "anneal.min_gain", "must be in (0, 1000]");
  if (!(max_gain >= min_gain && max_gain <= 1000.0))
    throw InputError("", 0, "anneal.max_gain", "must be in [min_gain, 1000]");
  if (!(ess_fraction > 0.0 && ess_fraction <= 1.0))
    throw InputError("", 0, "anneal.ess_fraction", "must be in (0, 1]");
}

namespace {

// ESS / N of the weights exp(log_weight + gain * log_likelihood), in log space: (sum w)^2 / (N sum w^2). The
// exponents and exps are computed in parallel into `scratch`, the max and the sums serially in index order, so
// the value is the serial loop's to the bit.
double EssFraction(const std::vector<double>& log_weight, const std::vector<double>& log_likelihood, double gain,
                   std::vector<double>& scratch) {
  const std::size_t n = log_weight.size();
  scratch.resize(n);
  const double max_a = ParallelMax(n, 0, -std::numeric_limits<double>::infinity(), [&](std::size_t i) {
    return scratch[i] = log_weight[i] + gain * log_likelihood[i];
  });
  if (!std::isfinite(max_a)) return 0.0;
  ParallelFor(n, 0, [&](std::size_t i) { scratch[i] = std::exp(scratch[i] - max_a); });
  double s1 = 0.0, s2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = scratch[i];
    s1 += e;
    s2 += e * e;
  }
  return s1 * s1 / (s2 * static_cast<double>(n));
}

// The largest gain in [min_gain, max_gain] with ESS / N >= ess_fraction (min_gain when even that is below it). ESS falls
// as the gain grows for all but contrived weight sets, so bisection finds it; 30 steps fix it to ~1e-8.
double AnnealingGain(const AnnealParams& a, const std::vector<double>& log_weight,
                     const std::vector<double>& log_likelihood) {
  if (!a.enabled || log_weight.empty()) return 1.0;
  std::vector<double> scratch;
  if (EssFraction(log_weight, log_likelihood, a.max_gain, scratch) >= a.ess_fraction) return a.max_gain;
  if (EssFraction(log_weight, log_likelihood, a.min_gain, scratch) < a.ess_fraction) return a.min_gain;
  double lo = a.min_gain, hi = a.max_gain;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (EssFraction(log_weight, log_likelihood, mid, scratch) >= a.ess_fraction ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

ParticleFilter::ParticleFilter(std::shared_ptr<const Map> map, const ParticleFilterParams& params)
    : map_(std::move(map)), params_(params), rng_(params.seed) {
  params_.ValidateOrThrow();
}

void ParticleFilter::InitGaussian(const Eigen::Isometry3d& T_world_base, double sigma_xy_m, double sigma_yaw_rad,
                                  const ImuAttitude& imu) {
  const std::size_t n = static_cast<std::size_t>(params_.num_particles);
  particles_.Resize(n);
  const Rpy rpy = RpyFromRotation(T_world_base.linear());
  std::normal_distribution<double> normal(0.0, 1.0);
  const double log_w = -std::log(static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    Particle p;
    p.x_m = T_world_base.translation().x() + sigma_xy_m * normal(rng_);
    p.y_m = T_world_base.translation().y() + sigma_xy_m * normal(rng_);
    p.z_m = T_world_base.translation().z();
    p.yaw_rad = WrapAngle(rpy.yaw_rad + sigma_yaw_rad * normal(rng_));
    p.roll_rad = rpy.roll_rad;
    p.pitch_rad = rpy.pitch_rad;
    p.log_weight = log_w;
    particles_.Set(i, p);
  }
  FollowTerrainOnly(imu);
}

void ParticleFilter::InitUniform(const MapBounds& region, const ImuAttitude& imu) {
  particles_ = DrawUniform(region, static_cast<std::size_t>(params_.num_particles));
  FollowTerrainOnly(imu);
}

ParticleSet ParticleFilter::DrawUniform(const MapBounds& region, std::size_t n) {
  const MapBounds mb = map_->Bounds();
  const double x0 = std::max(region.min_x_m, mb.min_x_m), x1 = std::min(region.max_x_m, mb.max_x_m);
  const double y0 = std::max(region.min_y_m, mb.min_y_m), y1 = std::min(region.max_y_m, mb.max_y_m);
  if (!(x1 > x0 && y1 > y0))
    throw InputError("", 0, "init.region", "the region does not overlap the map bounds");
  ParticleSet drawn;
  drawn.Resize(n);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), uyaw(-std::numbers::pi, std::numbers::pi);
  const double log_w = -std::log(static_cast<double>(n));
  const long long max_attempts = static_cast<long long>(params_.max_init_attempts_per_particle) * n;
  long long attempts = 0;
  for (std::size_t i = 0; i < n;) {
    if (++attempts > max_attempts)
      throw InputError("", 0, "init.region",
                       "found drivable ground for only " + std::to_string(i) + " of " + std::to_string(n) +
                           " particles (is the region inside the map's drivable area?)");
    const double x = ux(rng_), y = uy(rng_);
    const std::vector<double> levels =
        params_.drivable ? DrivableGroundHeights(*map_, x, y, *params_.drivable) : map_->GroundHeights(x, y);
    if (levels.empty()) continue;
    std::uniform_int_distribution<std::size_t> pick(0, levels.size() - 1);
    Particle p;
    p.x_m = x;
    p.y_m = y;
    p.z_m = levels[pick(rng_)];
    p.yaw_rad = uyaw(rng_);
    p.log_weight = log_w;
    drawn.Set(i, p);
    ++i;
  }
  return drawn;
}

void ParticleFilter::AddUniform(const MapBounds& region, std::size_t count) {
  if (count == 0) return;
  ParticleSet added = DrawUniform(region, count);
  pending_off_surface_ += FollowTerrain(*map_, params_.terrain, last_imu_, added, rng_);
  const std::size_t old = particles_.size();
  particles_.Resize(old + count);
  for (std::size_t k = 0; k < count; ++k) particles_.Set(old + k, added.Get(k));
  // Every particle as likely as any other: the old set has just been judged wrong, so it keeps no head start.
  const double log_w = -std::log(static_cast<double>(particles_.size()));
  std::fill(particles_.log_weight.begin(), particles_.log_weight.end(), log_w);
}

void ParticleFilter::ResampleTo(std::size_t count) {
  if (count == 0 || particles_.empty()) return;
  const std::vector<std::size_t> indices = LowVarianceResampleIndices(Weights(), count, rng_);
  ApplyResampling(particles_, indices);
}

void ParticleFilter::SetMaxParticles(int num_particles) {
  if (num_particles <= 0) throw InputError("", 0, "particles", "must be > 0");
  params_.num_particles = num_particles;
}

int ParticleFilter::FollowTerrainOnly(const ImuAttitude& imu) {
  last_imu_ = imu;
  const int off = FollowTerrain(*map_, params_.terrain, imu, particles_, rng_);
  pending_off_surface_ += off;
  return off;
}

void ParticleFilter::Predict(const OdometryIncrement& increment, const ImuAttitude& imu) {
  SampleOdometryMotion(params_.motion, increment, particles_, rng_);
  FollowTerrainOnly(imu);
}

CorrectionResult ParticleFilter::Correct(const MeasurementModel& model, const BeamSet& beams) {
  CorrectionResult result;
  std::vector<double> log_likelihood(particles_.size());
  model.LogLikelihoods(beams, particles_, log_likelihood);
  result.likelihood_gain = AnnealingGain(params_.anneal, particles_.log_weight, log_likelihood);
  ParallelFor(particles_.size(), 0,
              [&](std::size_t i) { particles_.log_weight[i] += result.likelihood_gain * log_likelihood[i]; });
  NormalizeLogWeights(particles_.log_weight);
  const std::vector<double> w = Weights();
  result.effective_sample_size = EffectiveSampleSize(w);
  result.weight_entropy = WeightEntropy(w);
  result.off_surface = pending_off_surface_;
  pending_off_surface_ = 0;
  result.estimate = EstimateFromBestCluster(particles_, w, params_.clustering, beams.update_stamp_s);
  if (ShouldResample(result.effective_sample_size, particles_.size(), params_.resample_ess_fraction)) {
    std::vector<std::size_t> indices = LowVarianceResampleIndices(w, particles_.size(), rng_);
    if (params_.kld.enabled) {
      // Size the set by the bins the resampled set occupies, between min_particles and num_particles.
      const std::size_t wanted = std::clamp<std::size_t>(
          KldParticleCount(CountOccupiedBins(particles_, indices, params_.kld), params_.kld.epsilon, params_.kld.z),
          static_cast<std::size_t>(std::min(params_.kld.min_particles, params_.num_particles)),
          static_cast<std::size_t>(params_.num_particles));
      if (wanted != particles_.size()) indices = LowVarianceResampleIndices(w, wanted, rng_);
    }
    ApplyResampling(particles_, indices);
    result.resampled = true;
  }
  return result;
}

void ParticleFilter::SetAnneal(const AnnealParams& anneal) {
  anneal.ValidateOrThrow();
  params_.anneal = anneal;
}

int ParticleFilter::Inject(std::span<const Particle> proposals) {
  const std::size_t n = particles_.size();
  const std::size_t count = std::min(proposals.size(), n);
  if (count == 0) return 0;
  for (std::size_t k = 0; k < count; ++k)
    if (std::isnan(proposals[k].log_weight) || proposals[k].log_weight == std::numeric_limits<double>::infinity())
      throw std::invalid_argument("ParticleFilter::Inject: a proposal's log_weight must be a number or -inf");
  NormalizeLogWeights(particles_.log_weight);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return particles_.log_weight[a] < particles_.log_weight[b]; });
  ParticleSet snapped;
  snapped.Resize(count);
  for (std::size_t k = 0; k < count; ++k) snapped.Set(k, proposals[k]);
  pending_off_surface_ += FollowTerrain(*map_, params_.terrain, last_imu_, snapped, rng_);
  for (std::size_t k = 0; k < count; ++k) particles_.Set(order[k], snapped.Get(k));
  NormalizeLogWeights(particles_.log_weight);
  return static_cast<int>(count);
}

std::vector<double> ParticleFilter::Weights() const { return NormalizedWeights(particles_.log_weight); }

PoseEstimate ParticleFilter::Estimate(double stamp_s) const {
  return EstimateFromBestCluster(particles_, Weights(), params_.clustering, stamp_s);
}

}  // namespace simloc
