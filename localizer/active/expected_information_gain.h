// Expected information gain of a laser tilt, the active-MCL paper's Eqs. 6-7 (Sec. 4), in nats and in log space.
// For each action a (a tilt) and each source cluster j, the beams of a are cast from the cluster's centre of mass
// m_j (its weighted mean position with z on the map surface, its mean heading, roll and pitch) to give the
// hypothetical measurement z^a_j; it occurs with probability w(I_j), the cluster's weight. The posterior after
// z^a_j is pi_ij = p(z^a_j | x[i]) w[i] / p(z^a_j | a), p(z^a_j | a) = sum_i p(z^a_j | x[i]) w[i], and
//   E[h(x | a)] = - sum_j w(I_j) sum_i pi_ij log pi_ij,   E[g(a)] = h(x) - E[h(x | a)],  h(x) = -sum_i w[i] log w[i].
// This is Fox et al.'s expectation (paper Eq. 5) with z sampled at the cluster centres; the paper's printed Eq. 7
// puts the joint p(z | x[i]) w[i] where the posterior belongs, which is not a probability for a many-beam z (its
// scale is the density of 30 ranges) and is not used here (docs/active.md). p(z | x) is the filter's own
// MeasurementModel (PredictRanges + ScoreBeams, with its tempering scale), so the gain sees what the update will.
//
// Modes: kExact casts the beams of every action from every particle (N x beams x actions rays) and scores every
// source measurement against every particle. kFast shares casts and refines where it matters:
//  1. the particles of a cluster are split into groups (a cluster gets about particle_casts * w(I_k) of them, at
//     least one), compact in x, y and heading (recursive weighted-median splits); every particle of group g takes
//     the likelihood of a cast from the group's weighted mean pose r_g: p(z | x[i]) ~ p(z | r_g(i)). The sum over
//     a group's particles is then closed-form, sum_{i in g} pi_i log pi_i = e^(a_g) (W_g a_g + S_g),
//     a_g = log p(z | r_g) - log p(z | a), S_g = sum w log w;
//  2. sharing a likelihood flattens the posterior inside a group, and with a sharp many-beam likelihood that
//     error is large exactly where the posterior concentrates (near each source). So the groups whose posterior
//     mass, weighted by the source's weight, reaches refine_mass for some (source, action) are cast again from
//     every member (at most refine_max_particles particles in all, the most important groups first), and their
//     particles enter the sums exactly. An unrefined group of mass pi_g errs by at most pi_g log |g| nats.
// The cost is bounded whatever N (particle_casts + refine_max_particles poses). refine_mass 0 with
// refine_max_particles >= N is the exact mode. Both modes use at most max_source_clusters sources (the heaviest;
// their weights renormalised) and the fast mode at most max_clusters particle-side clusters (the heaviest; the
// rest of the weight is left out and reported as `covered_weight` < 1).
#pragma once

#include <Eigen/Geometry>
#include <numbers>
#include <span>
#include <vector>

#include "localizer/common/beam_set.h"
#include "localizer/common/particle.h"
#include "localizer/filter/clustering.h"
#include "localizer/filter/measurement_model.h"
#include "localizer/map/map.h"

namespace simloc {

// How a tilt moves the laser: T_base_laser(tilt) = T_base_pantilt * Ry(tilt) * T_pantilt_laser (pan 0), and the
// fan the laser measures. Sign convention of the project: positive tilt turns the beam plane down.
struct LaserGeometry {
  Eigen::Isometry3d T_base_pantilt = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_pantilt_laser = Eigen::Isometry3d::Identity();
  int beams = 181;
  double fov_rad = std::numbers::pi;
  double max_range_m = 80.0;
  Eigen::Isometry3d T_base_laser(double tilt_rad) const;
  void ValidateOrThrow() const;
};

// The beams of one action: `beams` evenly spread over the fan (both ends included), unmeasured (NaN ranges).
BeamSet ActionBeams(const LaserGeometry& laser, double tilt_rad, int beams);

struct InformationGainParams {
  enum class Mode { kFast, kExact };
  Mode mode = Mode::kFast;
  int beams_per_action = 30;
  int max_source_clusters = 16;  // clusters whose centres give the hypothetical measurements
  int max_clusters = 2048;       // kFast: particle-side clusters evaluated
  int particle_casts = 96;       // kFast: groups (casting poses) over the particle side, about; >= 1
  double refine_mass = 0.01;      // kFast: groups of at least this source-weighted posterior mass are refined
  int refine_max_particles = 256; // kFast: particles cast one by one in the refinement, at most; >= 0
  // Cast and score each distinct casting pose once (copies, as resampling makes them, share the rows): the same
  // gains to the bit. false: every pose on its own (the old path, kept for the bench's in-process comparison).
  bool cast_distinct_poses_once = true;
  // Score each action's beams with the model's ScoreBeamGroups (the beam model: one log per action, the beams'
  // mixture values multiplied in linear space; gains within ~1e-12 relative of the per-beam sums). false: the
  // per-beam logs of ScoreBeams summed per action (MeasurementModel's default, the scoring before session 9;
  // kept for the bench's in-process comparison).
  bool fused_action_scoring = true;
  void ValidateOrThrow() const;
};

struct ActionGain {
  double tilt_rad = 0.0;
  double expected_entropy_nats = 0.0;  // E[h(x | a)]
  double expected_gain_nats = 0.0;     // h(x) - E[h(x | a)]
};

struct InformationGainResult {
  double entropy_nats = 0.0;  // h(x) of the (covered, renormalised) weights
  std::vector<ActionGain> actions;  // in the order of the tilts asked for
  int source_clusters = 0;
  double source_weight = 0.0;   // weight of the source clusters before renormalising
  double covered_weight = 1.0;  // weight of the particles the sums run over (kFast may leave light clusters out)
  int casting_poses = 0;        // poses the particle side was cast from (kFast: groups + refined; kExact: N)
  int refined_particles = 0;    // kFast: particles of the refined groups
  int distinct_casting_poses = 0;  // of the casting poses, the distinct ones (copies are cast and scored once)
  long long rays = 0;           // ray casts done
  double casting_ms = 0.0, scoring_ms = 0.0;
};

// E[g(a)] for every tilt. weights: normalised, one per particle; clusters: descending weight, a partition of the
// particles (ClusterParticles). Throws std::invalid_argument on mismatched sizes or no clusters.
InformationGainResult ExpectedInformationGains(const ParticleSet& particles, std::span<const double> weights,
                                               std::span<const ParticleCluster> clusters, const Map& map,
                                               const MeasurementModel& model, const LaserGeometry& laser,
                                               std::span<const double> tilts_rad,
                                               const InformationGainParams& params);

// The pose a cluster's beams are cast from: weighted mean x, y; z on the map surface nearest the mean z (the
// mean z when the map knows no ground there); circular means of roll, pitch and yaw.
Particle ClusterCentrePose(const ParticleSet& particles, std::span<const double> weights,
                           const ParticleCluster& cluster, const Map& map);

// Index of the largest gain (the first on ties, so equal gains pick the first action of the list).
int ArgMaxGain(std::span<const ActionGain> actions);

// A copy of `particles` whose roll and pitch are all the weighted circular means of the set. For a filter that
// takes roll and pitch from the IMU (TerrainFollowParams::use_imu_attitude) the per-particle attitude is fresh
// noise at every update, not a state: a downward fan's ground returns tell these noisy pitches apart sharply
// (a 0.3 deg pitch change moves a ground hit 7 m out by ~0.5 m), so the gain would reward learning noise that the
// next update redraws. Evaluating the gain on the shared attitude leaves only what x, y, z and yaw explain.
ParticleSet WithSharedAttitude(const ParticleSet& particles, std::span<const double> weights);

}  // namespace simloc
