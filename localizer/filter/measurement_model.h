// MeasurementModel: the pluggable seam for p(z | x). A model consumes beams as plain data (BeamSet, in the base
// frame of the update) and answers in three steps that can be used apart: which beams of the update's scans it
// uses (SelectBeams), the ranges it predicts for them from each particle (PredictRanges, the ray casts) and the
// log-likelihood of each measured beam given a predicted range (ScoreBeams). The particle filter asks for the
// per-particle sum (LogLikelihoods) of all particles at once, so a model can fuse the steps in an optimised
// path (the beam model does) as long as the three agree; an information-gain computation (active sensing)
// reuses PredictRanges and ScoreBeams of the very model that weighs the particles, and a beam classifier (COAG)
// labels the BeamSet before it is scored.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "localizer/common/beam_set.h"
#include "localizer/common/messages.h"
#include "localizer/common/particle.h"

namespace simloc {

// How well a set of beams is explained at one pose, against what the model itself expects (health signal).
struct BeamFit {
  int beams = 0;
  double mean_log_likelihood = std::numeric_limits<double>::quiet_NaN();  // per beam [nats]
  // E[log p(z | z*)] per beam when z is drawn from the model at the predicted ranges [nats]; NaN when the model
  // cannot say.
  double expected_mean_log_likelihood = std::numeric_limits<double>::quiet_NaN();
  // Share of the beams whose reading the hit (obstacle) part of the model explains best; NaN when the model has
  // no such part.
  double hit_share = std::numeric_limits<double>::quiet_NaN();
};

// What the localizer knows of an update's scans beside the scans themselves (for models that need gravity or
// the motion during a sweep, such as COAG's level sweep frame): per scan, the planar odometry pose of the base
// at the scan in the base at the update (the motion already applied to its T_base_laser) and the IMU's
// roll and pitch then; and the IMU's roll and pitch at the update.
struct ScanMotion {
  Eigen::Isometry3d T_update_scan = Eigen::Isometry3d::Identity();
  bool attitude_valid = false;
  double roll_rad = 0.0, pitch_rad = 0.0;
};
struct UpdateContext {
  std::vector<ScanMotion> scans;  // empty, or one per scan
  bool attitude_valid = false;
  double roll_rad = 0.0, pitch_rad = 0.0;
};

class MeasurementModel {
 public:
  virtual ~MeasurementModel() = default;

  // The beams of one update's scans that this model uses (default: all). The scans are those of one update,
  // each expressed in the base frame at the update: scan.T_base_laser already carries the odometry motion
  // between the scan and the update.
  virtual BeamSet SelectBeams(std::span<const LaserScan> scans) const { return BeamSetFromScans(scans); }
  // The same with the update's context; default: the context is not needed.
  virtual BeamSet SelectBeams(std::span<const LaserScan> scans, const UpdateContext& context) const {
    (void)context;
    return SelectBeams(scans);
  }

  // predicted_m_out[p * beams.size() + j]: the range beam j is predicted to measure from particle p, in
  // [0, model max range]; the max range means no return. predicted_m_out.size() == particles.size() *
  // beams.size(). Models may stop a cast where the score no longer depends on it (the beam model's truncation)
  // and report that point; a beam with a NaN range is always cast to the max range.
  virtual void PredictRanges(const BeamSet& beams, const ParticleSet& particles,
                             std::span<float> predicted_m_out) const = 0;
  // beam_log_likelihood_out[i] = log p(z_j | predicted_m[i]) for j = i % beams.size(), including any scale the
  // model applies to its sum, so the per-pose sums are LogLikelihoods. predicted_m holds one block of
  // beams.size() values per pose, as PredictRanges writes them. Beams with a NaN range score 0.
  virtual void ScoreBeams(const BeamSet& beams, std::span<const float> predicted_m,
                          std::span<double> beam_log_likelihood_out) const = 0;
  // Per-pose sums of ScoreBeams over contiguous groups of beams (an active-sensing decision's actions):
  // group_log_likelihood_out[p * groups + g] = sum of beam_log_likelihood over beams [group_first[g],
  // group_first[g + 1]) of pose p; groups = group_first.size() - 1, group_first from 0 to beams.size(). Default:
  // ScoreBeams and the sums in beam order; a model may fuse them (to within the rounding of those sums).
  virtual void ScoreBeamGroups(const BeamSet& beams, std::span<const float> predicted_m,
                               std::span<const std::size_t> group_first,
                               std::span<double> group_log_likelihood_out) const;
  // log p(beams | particle i) -> log_likelihood_out[i]; log_likelihood_out.size() == particles.size().
  // Default: PredictRanges, ScoreBeams and the sum per particle. Implementations must give the same numbers
  // whatever the thread count.
  virtual void LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                              std::span<double> log_likelihood_out) const;
  // The fit of the beams at one pose with its predicted ranges (one block); default: the mean of ScoreBeams,
  // no expectation, no hit share.
  virtual BeamFit Fit(const BeamSet& beams, std::span<const float> predicted_m) const;

  // LogLikelihoods(SelectBeams(scans), ...).
  void LogLikelihoods(std::span<const LaserScan> scans, const ParticleSet& particles,
                      std::span<double> log_likelihood_out) const {
    LogLikelihoods(SelectBeams(scans), particles, log_likelihood_out);
  }
  void LogLikelihoods(const LaserScan& scan, const ParticleSet& particles, std::span<double> log_likelihood_out) const {
    LogLikelihoods(std::span<const LaserScan>(&scan, 1), particles, log_likelihood_out);
  }
  virtual std::string Name() const = 0;
};

// Throws std::invalid_argument unless ScoreBeamGroups' sizes agree: group_first rises from 0 to `beams`,
// `predictions` is a whole number of poses, `outputs` one per pose and group.
void CheckBeamGroups(std::size_t beams, std::size_t predictions, std::span<const std::size_t> group_first,
                     std::size_t outputs);

}  // namespace simloc
