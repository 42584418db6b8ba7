// MCL update speed: milliseconds per update (motion + terrain + measurement weighting + resampling + clustered
// estimate) on a map, per particle count, wall clock and process CPU time. Every update weighs a cloud against
// a scan that belongs to it: before each update the cloud is drawn afresh for that update's scan (fixed seed),
// either as a tracking cloud (Gaussian around the scan's true pose, about the spread of a converged closed-loop
// cloud) or as a global cloud (uniform over a region with the global scenarios' model and beam budget). The
// scans are cast in the same map from random drivable true poses with the robot's laser mount. For
// `simloc bench mcl`; the figures are measured, never asserted.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "localizer/map/map.h"
#include "localizer/models/beam_model.h"
#include "localizer/models/likelihood_field_model.h"
#include "sim/bench/machine_load.h"

namespace simloc::sim {

// campus_tracking_field's likelihood-field model (scenarios/campus_tracking_field.yaml, tuned on seed 1).
inline constexpr double kTrackingFieldSigmaM = 0.2;
inline constexpr double kTrackingFieldAlphaHit = 0.9;
inline constexpr double kTrackingFieldAlphaRand = 0.1;
inline constexpr double kTrackingFieldScale = 1.0;

struct MclBenchParams {
  std::vector<int> particles = {1000};  // tracking clouds; each > 0
  int beams = 181;                      // beam budget of a tracking update (the beam model's max_beams); > 0
  int scan_beams = 181;                 // beams per scan, over 180 deg; >= 1
  // Spread of the tracking cloud around the scan's true pose: what campus_tracking's cloud keeps after it has
  // converged (docs/benchmarks.md).
  double tracking_sigma_xy_m = 0.1;
  double tracking_sigma_yaw_rad = 0.026;  // 1.5 deg
  // Global clouds: uniform over global_region (clipped to the map), weighed with global_model (the campus_global
  // scenario's tempered model and 40-beam budget, annealed like it).
  std::vector<int> global_particles = {100000, 500000};
  MapBounds global_region{-60, -40, 60, 40};
  BeamModelParams global_model = DefaultGlobalModel();
  // The models the global clouds are weighed with, each over every global_particles: "beam" (global_model) and
  // "likelihood_field" (field_model: the endpoint model of a FieldStart, same sigma, scale and budget).
  std::vector<std::string> global_models = {"beam", "likelihood_field"};
  LikelihoodFieldModelParams field_model = DefaultFieldModel();
  // The models the tracking clouds are weighed with, timed in turn on the same clouds and scans: "beam" (the
  // default BeamModelParams, budget `beams`) and "likelihood_field" (tracking_field_model, budget `beams`).
  std::vector<std::string> tracking_models = {"beam"};
  LikelihoodFieldModelParams tracking_field_model = DefaultTrackingFieldModel();
  int threads = 1;                                                 // of the models; > 0
  Eigen::Isometry3d T_base_laser = Eigen::Isometry3d::Identity();  // the robot's laser at tilt 0
  double max_range_m = 40.0;
  double seconds_per_size = 2.0;  // time budget per case, between min_updates and max_updates
  int min_updates = 3;
  int max_updates = 200;
  int poses = 16;  // random true poses; every update uses the next one
  uint64_t seed = 20240601;
  void ValidateOrThrow() const;  // InputError naming the option

  // campus_global's beam model: sigma 0.5 m, log-likelihood x 0.1, 40 beams.
  static BeamModelParams DefaultGlobalModel();
  // campus_global_field's start model: sigma 0.5 m, log-likelihood x 0.1, 40 beams, field 0.2 m / 2 m.
  static LikelihoodFieldModelParams DefaultFieldModel();
  // campus_tracking_field's model (sigma, alpha_hit, alpha_rand, scale of the constants below; field 0.2 m / 2 m).
  static LikelihoodFieldModelParams DefaultTrackingFieldModel();
};

struct MclBenchCase {
  std::string cloud;  // "tracking" or "global"
  std::string model = "beam";  // "beam" or "likelihood_field"
  int particles = 0;
  // Beams weighed per update, the mean over the updates (the budget, or fewer when the scan has fewer; the
  // likelihood-field model scores only returns, so fewer on scans into open space).
  int beams = 0;
  int updates = 0;
  double median_ms = 0.0;  // per update, wall clock: a shared machine's stalls move the mean, not the median
  double mean_ms = 0.0, max_ms = 0.0;
  double cpu_ms = 0.0;         // process CPU time per update (all threads), mean
  double cpu_median_ms = 0.0;  // the same, median
  double predict_ms = 0.0;     // motion + terrain part of the mean
  double correct_rays_per_s = 0.0;  // particles x beams / (mean - predict), wall clock
  double time_per_particle_vs_first = 1.0;  // of the first case of the same cloud; 1.0: proportional
};

struct MclBenchResult {
  int poses = 0;         // drivable true poses found
  int global_poses = 0;  // of them inside the global region (the global cases' truths)
  std::vector<MclBenchCase> cases;  // tracking cases in the order of params.particles, then the global ones
  double field_build_s = 0.0;      // wall time of the distance fields' builds (0 when not used)
  double field_build_cpu_s = 0.0;  // its process CPU time
  std::size_t field_bytes = 0;     // its memory
  MachineLoad load;
};

// Throws InputError when the map has no drivable cell. `on_case` (may be empty) sees each case when done,
// so a caller can print progress.
MclBenchResult RunMclBench(std::shared_ptr<const Map> map, const MclBenchParams& params,
                           const std::function<void(const MclBenchCase&)>& on_case = {});

// CPU seconds of the whole process (all threads) [s].
double ProcessCpuSeconds();

}  // namespace simloc::sim
