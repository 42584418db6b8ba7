// The default composition of a measurement model's steps.
#include "localizer/filter/measurement_model.h"

#include <algorithm>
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

void MeasurementModel::ScoreBeamGroups(const BeamSet& beams, std::span<const float> predicted_m,
                                       std::span<const std::size_t> group_first,
                                       std::span<double> group_log_likelihood_out) const {
  const std::size_t k = beams.size();
  CheckBeamGroups(k, predicted_m.size(), group_first, group_log_likelihood_out.size());
  const std::size_t groups = group_first.size() - 1, poses = k > 0 ? predicted_m.size() / k : 0;
  std::vector<double> scores(predicted_m.size());
  ScoreBeams(beams, predicted_m, scores);
  for (std::size_t p = 0; p < poses; ++p)
    for (std::size_t g = 0; g < groups; ++g) {
      double sum = 0.0;
      for (std::size_t j = group_first[g]; j < group_first[g + 1]; ++j) sum += scores[p * k + j];
      group_log_likelihood_out[p * groups + g] = sum;
    }
}

void CheckBeamGroups(std::size_t beams, std::size_t predictions, std::span<const std::size_t> group_first,
                     std::size_t outputs) {
  if (group_first.empty() || group_first.front() != 0 || group_first.back() != beams ||
      !std::is_sorted(group_first.begin(), group_first.end()))
    throw std::invalid_argument("ScoreBeamGroups: group_first must rise from 0 to beams.size()");
  if (beams == 0 ? predictions != 0 : predictions % beams != 0)
    throw std::invalid_argument("ScoreBeamGroups: one block of beams.size() predictions per pose");
  const std::size_t poses = beams > 0 ? predictions / beams : 0;
  if (outputs != poses * (group_first.size() - 1))
    throw std::invalid_argument("ScoreBeamGroups: one output per pose and group");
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
