// ParticleFilter: the sampling-importance-resampling core of 6-DOF MCL on a 3-D map. It owns the particle set
// and the one random generator (every draw is sequential, so a seed fixes the result whatever the thread
// count; large sets run their per-particle loops in parallel with the serial loops' numbers, parallel_loops.h).
// Steps: Predict (odometry motion +
// terrain following), Correct (a MeasurementModel's log-likelihoods, log-space normalisation, ESS / entropy,
// low-variance resampling when ESS < fraction * N), Inject (proposals with importance weights, the hook for
// Mixture-MCL and place recognition), and the estimate from the best cluster.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "localizer/filter/clustering.h"
#include "localizer/map/drivable_ground.h"
#include "localizer/map/map.h"
#include "localizer/filter/measurement_model.h"
#include "localizer/filter/motion_model.h"
#include "localizer/common/particle.h"
#include "localizer/filter/resampling.h"

namespace simloc {

// Adaptive annealing of the likelihood (the annealed particle filter's survival-rate rule, Deutscher 2000, and
// adaptive tempering in SMC): each correction raises the model's log-likelihood to the largest gain in
// [min_gain, max_gain] that still leaves ESS >= ess_fraction * N (min_gain when even that is below it). While
// the particles are spread over many hypotheses (a uniform global start), one scan at full strength would
// leave a single survivor, usually ~1 m off, so the gain drops and a fixed share of the particles survives
// each step; once the set has concentrated, the likelihoods differ little and the gain rises towards
// max_gain, so the model becomes sharp and the thin tail away from the true pose dies out.
struct AnnealParams {
  bool enabled = false;
  double min_gain = 1.0;
  double max_gain = 1.0;       // 1 / log_likelihood_scale makes the full-strength model the ceiling
  double ess_fraction = 0.3;   // below resample_ess_fraction, so a boosted correction resamples
  void ValidateOrThrow() const;
};

struct ParticleFilterParams {
  int num_particles = 1000;
  double resample_ess_fraction = 0.5;  // resample when ESS < this * N
  uint64_t seed = 1;
  OdometryMotionParams motion;
  TerrainFollowParams terrain;
  ClusteringParams clustering;
  KldParams kld;  // adaptive particle count after resampling (off by default)
  AnnealParams anneal;  // adaptive likelihood gain (off by default: tracking uses the model as it is)
  int max_init_attempts_per_particle = 1000;  // rejection sampling of the global init
  // The global init draws only ground the robot could stand on (footprint, slope, head-room, terrain extent);
  // nullopt: every GroundHeights level.
  std::optional<DrivableGroundParams> drivable;
  void ValidateOrThrow() const;
};

struct CorrectionResult {
  double effective_sample_size = 0.0;  // after weighting, before resampling
  double weight_entropy = 0.0;
  bool resampled = false;
  int off_surface = 0;
  double likelihood_gain = 1.0;  // the annealing gain applied to the model's log-likelihoods
  PoseEstimate estimate;  // from the best cluster, before resampling
};

class ParticleFilter {
 public:
  ParticleFilter(std::shared_ptr<const Map> map, const ParticleFilterParams& params);
  ParticleFilter(const ParticleFilter&) = delete;
  ParticleFilter& operator=(const ParticleFilter&) = delete;

  // Tracking: x, y, yaw Gaussian around T_world_base; z on the surface nearest its z; attitude as configured.
  void InitGaussian(const Eigen::Isometry3d& T_world_base, double sigma_xy_m, double sigma_yaw_rad,
                    const ImuAttitude& imu);
  // Global: uniform over the drivable area inside region (clipped to the map; params.drivable when set), any
  // heading; a cell with several drivable levels gets each level with equal probability. Throws InputError when the region holds no
  // drivable surface.
  void InitUniform(const MapBounds& region, const ImuAttitude& imu);
  // Kidnap recovery (MclLocalizer's `recovery`): appends `count` particles drawn as InitUniform draws them (over
  // the drivable ground of region, any heading), snapped to the terrain with the last IMU attitude, and makes
  // every weight of the grown set equal. Throws InputError as InitUniform.
  void AddUniform(const MapBounds& region, std::size_t count);
  // Low-variance resampling to exactly `count` particles (the recovery's shrink back), weights equal after it.
  void ResampleTo(std::size_t count);
  // The largest set KLD resampling may keep (params.num_particles) from now on; the recovery raises it while the
  // grown set searches.
  void SetMaxParticles(int num_particles);

  void Predict(const OdometryIncrement& increment, const ImuAttitude& imu);
  // Re-snaps z and attitude without moving (first scan, attitude changes).
  int FollowTerrainOnly(const ImuAttitude& imu);
  // beams: those of one update in the update's base frame (see MeasurementModel); the estimate is stamped with
  // beams.update_stamp_s.
  CorrectionResult Correct(const MeasurementModel& model, const BeamSet& beams);
  CorrectionResult Correct(const MeasurementModel& model, std::span<const LaserScan> scans) {
    return Correct(model, model.SelectBeams(scans));
  }
  CorrectionResult Correct(const MeasurementModel& model, const LaserScan& scan) {
    return Correct(model, std::span<const LaserScan>(&scan, 1));
  }

  // Proposals (Mixture-MCL's dual samples, the camera's pointed particles) replace the lowest-weight particles,
  // at most N of them. Each proposal's log_weight is its importance log-weight on the scale of the set's
  // normalised log-weights: log(1/N) makes it as likely as an average particle; a proposal drawn from q with
  // target p carries log(p/q) plus that. x, y and yaw are taken as given; z (the drivable surface nearest the
  // proposal's z) and roll/pitch are set by FollowTerrain, the code prediction uses, with the last IMU
  // attitude the filter saw, so an off-surface proposal gets the same penalty as a particle that drove off.
  // Then the set is renormalised. Returns the number of particles replaced.
  int Inject(std::span<const Particle> proposals);

  // Replaces the annealing schedule from the next correction on (the localizer turns it off once converged).
  void SetAnneal(const AnnealParams& anneal);

  PoseEstimate Estimate(double stamp_s) const;
  std::vector<double> Weights() const;  // normalised linear weights
  const ParticleSet& particles() const { return particles_; }
  const ParticleFilterParams& params() const { return params_; }

 private:
  // `n` particles uniform over region's drivable ground (not yet terrain-snapped); the draws of InitUniform.
  ParticleSet DrawUniform(const MapBounds& region, std::size_t n);

  std::shared_ptr<const Map> map_;
  ParticleFilterParams params_;
  ParticleSet particles_;
  std::mt19937_64 rng_;
  ImuAttitude last_imu_;  // of the last terrain following, for Inject
  int pending_off_surface_ = 0;
};

}  // namespace simloc
