// BeamModel: the classic laser beam mixture of COAG Eq. 2 / Thrun Ch. 6.3, evaluated in log space. Each
// selected beam is ray-cast in the map from each particle's laser pose (T_world_base(particle) *
// scan.T_base_laser, which already carries tilt and pan) and the measured range z is scored against the
// predicted range z*:
//   p(z | z*) = a_hit N(z; z*, sigma^2) + a_short lambda e^(-lambda z) [z < z*] + a_rand / z_max + a_max [z = z_max]
// The COAG paper names the Gaussian part p_obst with weight alpha_obst; here it is alpha_hit, and the short
// (unexpected obstacle) exponential is an optional fourth part (alpha_short, 0 in the COAG preset).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "localizer/map/map.h"
#include "localizer/filter/measurement_model.h"

namespace simloc {

struct BeamModelParams {
  // Defaults for exact MLS maps built from the world geometry at 0.1 m: sigma covers the 0.1 m cell
  // quantisation, the ~0.1-0.2 m spread of a tracking cloud and the small attitude errors that move grazing
  // beams, rather than the laser's 1 cm noise (a sigma near the sensor noise starves 1,000 particles).
  double sigma_m = 0.2;
  double alpha_hit = 0.8;
  double alpha_short = 0.05;
  double lambda_short_per_m = 0.2;
  double alpha_rand = 0.05;
  double alpha_max = 0.05;
  // Beams used per update, evenly spread over the fan, or over the fans of all the update's scans one after the
  // other (0 or >= beam count: all).
  int max_beams = 60;
  // Ranges are clipped here (and at the scan's own max range): beyond it a reading counts as "max range" both
  // measured and predicted, which bounds the ray length [m].
  double max_range_m = 40.0;
  double min_range_m = 0.1;  // shorter readings are ignored (robot self-hits)
  // A beam that measured z is cast only to z + truncate_sigmas * sigma_m: a prediction beyond that scores as if
  // it were there. The Gaussian part is then below c_hit * exp(-truncate_sigmas^2 / 2) (1.5e-8 c_hit at 6), far
  // under the random floor, and the short part is the same for every z* > z, so the score changes by less than
  // 1e-4 in log while the walks of wrong particles stop early. 0 casts every beam to max range.
  double truncate_sigmas = 6.0;
  // Multiplies the summed log-likelihood: < 1 tempers the independence assumption of neighbouring beams.
  double log_likelihood_scale = 1.0;
  int threads = 0;                 // CastBatch / scoring threads; <= 0: all cores
  int particles_per_chunk = 2048;  // bounds the ray buffer for 500,000 particles
  void ValidateOrThrow() const;
};

// COAG paper defaults for aerial elevation maps: alpha_obst 0.05, alpha_rand 0.001, alpha_max 0.005,
// sigma^2 = 1 m^2.
BeamModelParams CoagBeamModelParams();

// Log of the mixture for one beam; `measured_max` / `predicted_max` say the reading / prediction is at or
// beyond z_max. Exposed for tests and plots.
double BeamLogLikelihood(const BeamModelParams& params, double measured_m, bool measured_max, double predicted_m,
                         bool predicted_max, double z_max_m);

// Indices of the beams used for a scan of `beam_count` beams.
std::vector<int> SelectBeams(int beam_count, int max_beams);

// E[log p(z | z*)] and the probability that the hit part explains z best, when z is drawn from the mixture
// itself at the predicted range z* (numerical integration over [0, z_max] plus the max-range point mass).
// For the health signal: what a correct pose scores per beam on average. Exposed for tests.
struct BeamExpectation {
  double mean_log_likelihood = 0.0;
  double hit_share = 0.0;
};
BeamExpectation ExpectedBeamLogLikelihood(const BeamModelParams& params, double predicted_m, bool predicted_max,
                                          double z_max_m);

class BeamModel final : public MeasurementModel {
 public:
  BeamModel(std::shared_ptr<const Map> map, const BeamModelParams& params);
  using MeasurementModel::LogLikelihoods;
  // The beams of all scans share the max_beams budget, evenly spread over their concatenation (see the .cc);
  // readings under min_range_m are left out.
  BeamSet SelectBeams(std::span<const LaserScan> scans) const override;
  // Casts truncated at measured + truncate_sigmas * sigma_m report that limit when nothing is hit before it.
  // z_max is min(max_range_m, beams.max_range_m).
  void PredictRanges(const BeamSet& beams, const ParticleSet& particles,
                     std::span<float> predicted_m_out) const override;
  void ScoreBeams(const BeamSet& beams, std::span<const float> predicted_m,
                  std::span<double> beam_log_likelihood_out) const override;
  // One log per group: the mixture values of a group's beams multiplied in linear space (as LogLikelihoods
  // does), so an action of 30 beams costs one log instead of 30. Equal to the sums of ScoreBeams to ~1e-12
  // (tests/localizer/models/beam_model_test.cc).
  void ScoreBeamGroups(const BeamSet& beams, std::span<const float> predicted_m, std::span<const std::size_t> group_first,
                       std::span<double> group_log_likelihood_out) const override;
  // The fused hot path: casts in particle chunks, scores in linear space with one log per ~30 beams. Equal to
  // the sums of ScoreBeams over PredictRanges to ~1e-12 (tests/localizer/models/beam_model_test.cc).
  void LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                      std::span<double> log_likelihood_out) const override;
  // Adds the model's expectation (ExpectedBeamLogLikelihood, unscaled like the mean) and the hit share:
  // the share of measured beams whose hit part is the largest of the mixture's parts.
  BeamFit Fit(const BeamSet& beams, std::span<const float> predicted_m) const override;
  std::string Name() const override { return "beam"; }
  const BeamModelParams& params() const { return params_; }

 private:
  struct Prepared;
  Prepared Prepare(const BeamSet& beams) const;
  // Casts beams from particles [first, first + count) into ranges (beam-major: ranges[j * count + p]), each
  // already turned into z* (the hit, or the beam's cast limit when nothing was hit before it).
  void CastChunk(const BeamSet& beams, const Prepared& prep, const ParticleSet& particles, int first, int count,
                 std::vector<Ray>& rays, std::vector<float>& ranges) const;
  // CastChunk over all particles in chunks of particles_per_chunk, handing each chunk's z* to `use`.
  void ForEachChunk(const BeamSet& beams, const Prepared& prep, const ParticleSet& particles,
                    const std::function<void(int first, int count, const std::vector<float>& z_star)>& use) const;

  std::shared_ptr<const Map> map_;
  BeamModelParams params_;
};

}  // namespace simloc
