// The default composition of a measurement model's steps.
#include "localizer/filter/measurement_model.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace simloc {

void MeasurementModel::LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                                      std::span<double> log_likelihood_out) const {
  if (log_likelihood_out.size() != particles.size())
    throw std::invalid_argument("LogLikelihoods: one output per particle");
  const std::size_t k = beams.size();
  std::vector<float> predicted(particles.size() * k);
  PredictRanges(beams, particles, predicted);
  std::vector<double> scores(predicted.size());
  ScoreBeams(beams, predicted, scores);
  for (std::size_t p = 0; p < particles.size(); ++p) {
    double sum = 0.0;
    for (std::size_t j = 0; j < k; ++j) sum += scores[p * k + j];
    log_likelihood_out[p] = sum;
  }
}

BeamFit MeasurementModel::Fit(const BeamSet& beams, std::span<const float> predicted_m) const {
  BeamFit fit;
  std::vector<double> scores(predicted_m.size());
  ScoreBeams(beams, predicted_m, scores);
  double sum = 0.0;
  for (std::size_t j = 0; j < beams.size() && j < scores.size(); ++j) {
    if (std::isnan(beams.range_m[j])) continue;
    sum += scores[j];
    ++fit.beams;
  }
  if (fit.beams > 0) fit.mean_log_likelihood = sum / fit.beams;
  return fit;
}

}  // namespace simloc
