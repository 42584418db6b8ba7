// LikelihoodFieldModel: the likelihood-field (endpoint) model of Thrun et al., Probabilistic Robotics Ch. 6.4, in
// 3-D: each selected beam's measured endpoint, placed by the particle's laser pose (T_world_base(particle) *
// scan.T_base_laser), is scored by its distance d to the nearest map surface, read from a DistanceField:
//   p(z | x) = alpha_hit N(d; 0, sigma^2) + alpha_rand / z_max,
// in log space, times log_likelihood_scale. No ray is walked: one transform and one lookup per beam, so a
// wide-open global cloud of 500,000 particles is weighed in a fraction of the beam model's time. It does not
// know what lies between the laser and the endpoint (a beam through a wall scores as well as one through free
// space), and no-return beams carry no information in it (they score 0). It serves the first, wide updates of
// a global start (MclParams::field_start, then the beam model), or a whole run (MclParams::field), tracking
// included, as amcl's likelihood_field model does in 2-D.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>

#include "localizer/filter/measurement_model.h"
#include "localizer/map/distance_field.h"
#include "localizer/map/map.h"

namespace simloc {

struct LikelihoodFieldModelParams {
  DistanceFieldParams field;         // the distance field built from the map
  double sigma_m = 0.5;              // of the Gaussian on the endpoint's distance to the nearest surface
  double alpha_hit = 0.9;            // weight of the Gaussian part
  double alpha_rand = 0.1;           // weight of the uniform part (density alpha_rand / max_range_m); > 0
  int max_beams = 40;                // beams per update, evenly spread as BeamModel's (0: all)
  double max_range_m = 40.0;         // readings at or beyond it (and no-return beams) are not scored
  double min_range_m = 0.1;          // shorter readings are ignored (robot self-hits)
  double log_likelihood_scale = 0.1;  // multiplies the summed log-likelihood (tempering)
  int threads = 0;                    // <= 0: all cores
  void ValidateOrThrow() const;       // InputError naming the key
};

// log(alpha_hit N(d; 0, sigma^2) + alpha_rand / z_max), unscaled. Exposed for tests.
double EndpointLogLikelihood(const LikelihoodFieldModelParams& params, double distance_m, double z_max_m);
// E[EndpointLogLikelihood] per beam when the reading follows the model: with weight alpha_hit / (alpha_hit +
// alpha_rand) the endpoint is |N(0, sigma^2)| off the surface, else uniform in [0, truncation_m] (unscaled).
double ExpectedEndpointLogLikelihood(const LikelihoodFieldModelParams& params, double z_max_m, double truncation_m);

class LikelihoodFieldModel final : public MeasurementModel {
 public:
  // Builds the distance field of `map` (DistanceField::FromMap; about a second for the campus).
  LikelihoodFieldModel(std::shared_ptr<const Map> map, const LikelihoodFieldModelParams& params);
  // With a field built elsewhere (shared between models); params.field is then not used.
  LikelihoodFieldModel(std::shared_ptr<const DistanceField> field, const LikelihoodFieldModelParams& params);

  using MeasurementModel::LogLikelihoods;
  // Beams spread evenly over the update's scans, as BeamModel::SelectBeams; dropouts, self-hits (under
  // min_range_m) and no-return beams are left out, since this model cannot score them.
  BeamSet SelectBeams(std::span<const LaserScan> scans) const override;
  // This model predicts no range: predicted_m_out holds, per particle and beam, the distance [m] of the
  // measured endpoint to the nearest surface (at most the field's truncation), which is what ScoreBeams scores;
  // 0 for beams it does not score (no return, beyond max_range_m, unmeasured).
  void PredictRanges(const BeamSet& beams, const ParticleSet& particles,
                     std::span<float> predicted_m_out) const override;
  void ScoreBeams(const BeamSet& beams, std::span<const float> predicted_m,
                  std::span<double> beam_log_likelihood_out) const override;
  // The fused path: one transform, one lookup and one table read per beam; equal to the sums of ScoreBeams over
  // PredictRanges up to the 8-bit quantisation of the stored distance, and identical for every thread count.
  void LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                      std::span<double> log_likelihood_out) const override;
  // Over the scored beams: the mean log-likelihood, its expectation under the model
  // (ExpectedEndpointLogLikelihood) and the hit share (beams whose Gaussian part exceeds the uniform part), so
  // EstimateHealth can judge a run on this model as on the beam model.
  BeamFit Fit(const BeamSet& beams, std::span<const float> predicted_m) const override;
  std::string Name() const override { return "likelihood_field"; }

  const LikelihoodFieldModelParams& params() const { return params_; }
  const DistanceField& field() const { return *field_; }

 private:
  bool Scored(const BeamSet& beams, std::size_t j) const;
  double ZMax(const BeamSet& beams) const;

  std::shared_ptr<const DistanceField> field_;
  LikelihoodFieldModelParams params_;
};

}  // namespace simloc
