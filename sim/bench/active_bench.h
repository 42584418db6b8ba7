// Active-MCL decision speed and fast-vs-exact agreement (localizer/active/expected_information_gain.h): the time
// of one tilt decision (clustering, casting, scoring) for a particle set at random drivable poses of a map, per
// particle count, and, for the smaller sets, how often the fast (cluster-shared) mode picks the action the exact
// mode picks and how far its gains are off. Sets up to `tracking_max_particles` are tracking clouds (Gaussian
// 0.3 m, 5 deg around the pose); larger ones are global (uniform over the map's drivable ground), as in the
// paper's 500,000-particle global localization. For `simloc bench active`; figures are measured, never asserted.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "localizer/active/expected_information_gain.h"
#include "localizer/map/map.h"
#include "localizer/models/beam_model.h"
#include "sim/bench/machine_load.h"

namespace simloc::sim {

struct ActiveBenchParams {
  std::vector<int> particles = {1000, 100000, 500000};  // each > 0
  int tracking_max_particles = 10000;
  std::vector<double> tilts_rad;  // the action set; empty: the default 11
  LaserGeometry laser;
  InformationGainParams gain;     // mode ignored: fast always, exact where `exact_max_particles` allows
  BeamModelParams beam;
  int exact_max_particles = 1000;  // exact mode (and the agreement) only up to this size
  int poses = 8;                   // random drivable poses; each case repeats over them
  double ground_tolerance_m = 0.15;
  // Tracking clouds: Gaussian spread around the pose. Roll and pitch follow the terrain under the pose (the map's
  // surface normal, as the robot would stand) plus per-particle Gaussian noise of attitude_sigma_rad, the same
  // noise the filter's terrain follower adds to the IMU's angles (TerrainFollowParams::attitude_sigma_rad).
  // level_attitude keeps the old bench: roll = pitch = 0 for every particle and the true pose.
  double cloud_sigma_xy_m = 0.3;
  double cloud_sigma_yaw_rad = 5.0 * 3.14159265358979323846 / 180.0;
  double attitude_sigma_rad = 0.0;
  bool level_attitude = true;
  // Evaluate the gains on the cloud with every particle's roll and pitch replaced by the cloud's weighted mean
  // (WithSharedAttitude): what the active policy does with attitude: shared.
  bool shared_attitude = false;
  // Tracking clouds: only this many distinct particles, the others copies of them in turn (a resampled filter
  // cloud: a tracking update keeps a few dozen parents of 1,000); 0: every particle drawn on its own.
  int distinct_particles = 0;
  // Also run every decision the old way, in the same process, for the CPU ratio and a comparison of the gains:
  // the scoring before session 9 (InformationGainParams::fused_action_scoring = false: per-beam logs summed).
  bool compare_old = false;
  uint64_t seed = 20240611;
  void ValidateOrThrow() const;    // InputError naming the option
};

// compare_old, per mode: of `decisions`, those whose every gain was the same double in both paths and those where
// both picked the same action; the largest |new - old| / |old| over the gains; the old path's median CPU [ms].
struct OldPathComparison {
  int decisions = 0;  // 0: not run
  int identical = 0, same_choice = 0;
  double gain_rel_diff_max = 0.0;
  double old_cpu_ms = -1.0;
};

struct ActiveBenchCase {
  int particles = 0;
  bool global = false;
  int decisions = 0;
  double clusters_mean = 0.0;
  // Medians over the decisions [ms], wall clock.
  double clustering_ms = 0.0, casting_ms = 0.0, scoring_ms = 0.0, total_ms = 0.0;
  double covered_weight_mean = 1.0;  // of the fast mode (max_clusters)
  // Exact mode (when run): its median total, and the agreement of the fast mode with it.
  int exact_decisions = 0;
  double exact_total_ms = 0.0;
  double same_action_share = -1.0;      // fast argmax == exact argmax; -1: not measured
  double gain_abs_error_mean = -1.0;    // |fast - exact| over every action [nats]
  double gain_abs_error_max = -1.0;
  double chosen_gain_loss_mean = -1.0;  // exact gain of the exact choice minus exact gain of the fast choice
  double cpu_ms = 0.0, exact_cpu_ms = 0.0;  // medians of the process CPU time per decision (all threads) [ms]
  double refined_particles_mean = 0.0, casting_poses_mean = 0.0;  // of the fast mode
  double distinct_casting_poses_mean = 0.0;  // of the fast mode: poses cast (copies once), sources excluded
  OldPathComparison fast_vs_old, exact_vs_old;  // compare_old
  // Per action (the bench's tilts, in order): how often the exact / fast mode chose it, its mean exact gain
  // [nats], and from the cloud's true pose the share of its beams that return and that return from the ground
  // (a hit within ground_tolerance_m above a drivable surface of the map at the hit's x, y).
  std::vector<int> exact_choices, fast_choices;
  std::vector<double> exact_gain_mean, return_share, ground_share;
};

struct ActiveBenchResult {
  int actions = 0;
  std::vector<ActiveBenchCase> cases;
  MachineLoad load;
};

ActiveBenchResult RunActiveBench(std::shared_ptr<const Map> map, const ActiveBenchParams& params,
                                 const std::function<void(const ActiveBenchCase&)>& on_case = {});

}  // namespace simloc::sim
