// CoagModel: the COAG measurement model (paper Section 4.1). At each update the tilt sweep's points are put in
// the level frame and classified (coag_features.h); each feature of a used class (default CO and PCO) becomes
// one beam from its scan's laser origin towards the point, with the point's range, labelled with its class.
// Those beams are ray-cast in the (elevation) map from each particle and scored by the beam model, with the
// paper's parameters by default (CoagBeamModelParams). Plugs into MclLocalizer as its MeasurementModel.
#pragma once

#include <memory>
#include <string>

#include "localizer/coag/coag_features.h"
#include "localizer/filter/measurement_model.h"
#include "localizer/map/map.h"
#include "localizer/models/beam_model.h"

namespace simloc {

// The features of one update, with the beams made of them (all classes); for the model, the table and plots.
struct CoagSweepResult {
  LevelSweep sweep;
  std::vector<CoagFeature> features;
  BeamSet beams;  // one beam per feature, in the update's base frame, label = CoagClass
};
CoagSweepResult ClassifySweep(std::span<const LaserScan> scans, const UpdateContext& context, const CoagParams& params);

class CoagModel final : public MeasurementModel {
 public:
  CoagModel(std::shared_ptr<const Map> map, const BeamModelParams& beam, const CoagParams& coag);
  // Without a context the scans count as level and taken at the update.
  BeamSet SelectBeams(std::span<const LaserScan> scans) const override;
  BeamSet SelectBeams(std::span<const LaserScan> scans, const UpdateContext& context) const override;
  void PredictRanges(const BeamSet& beams, const ParticleSet& particles, std::span<float> predicted_m_out) const override {
    beam_.PredictRanges(beams, particles, predicted_m_out);
  }
  void ScoreBeams(const BeamSet& beams, std::span<const float> predicted_m,
                  std::span<double> beam_log_likelihood_out) const override {
    beam_.ScoreBeams(beams, predicted_m, beam_log_likelihood_out);
  }
  using MeasurementModel::LogLikelihoods;
  void LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                      std::span<double> log_likelihood_out) const override {
    beam_.LogLikelihoods(beams, particles, log_likelihood_out);
  }
  BeamFit Fit(const BeamSet& beams, std::span<const float> predicted_m) const override {
    return beam_.Fit(beams, predicted_m);
  }
  std::string Name() const override { return "coag"; }
  const CoagParams& coag_params() const { return coag_; }

 private:
  BeamModel beam_;
  CoagParams coag_;
};

}  // namespace simloc
