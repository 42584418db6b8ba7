// EstimateHealth: the localizer's own judgement of its estimate (PoseEstimate::status), from its data alone,
// never from ground truth. After every update it looks at how well the update's beams fit the map at the
// estimate against what the measurement model itself expects there (MeasurementModel::Fit: the mean per-beam
// log-likelihood, its expectation, the share of beams the hit part explains) and at how much the particles
// agree (their x-y spread and the number of separate hypotheses). Rules and the reasons for every threshold:
// docs/localizer.md, "Health signal".
//   lost:      the particles agree on a pose whose fit has been bad for lost_after_bad_updates updates in a row
//              (a wrong map, a kidnapped robot); it stays lost until recover_after_good_updates good fits in a
//              row.
//   uncertain: not lost, and the particles disagree: spread above max_tracking_spread_m or more than one
//              significant hypothesis (a global start, a symmetric place).
//   tracking:  otherwise.
// One odd scan never flips the status: a single bad fit only counts towards `lost`; an update without scored
// beams changes no count.
#pragma once

#include "localizer/common/messages.h"
#include "localizer/filter/measurement_model.h"

namespace simloc {

struct HealthParams {
  // A fit is bad when the mean per-beam log-likelihood is this far below its expectation [nats per beam] ...
  double max_log_likelihood_deficit = 1.5;
  // ... or when fewer than this share of the beams are explained by the hit part.
  double min_hit_share = 0.5;
  int lost_after_bad_updates = 3;
  int recover_after_good_updates = 2;
  // The particles agree when their x-y spread (sqrt of the largest eigenvalue of the weighted x-y covariance)
  // is at most this [m] and there is only one significant hypothesis.
  double max_tracking_spread_m = 0.5;
  // A cluster (clustering.h) is a separate hypothesis when it holds at least this weight and its centroid lies
  // farther than hypothesis_separation_m from the best cluster's.
  double significant_cluster_weight = 0.1;
  double hypothesis_separation_m = 1.0;
  void ValidateOrThrow() const;
};

// What the health decision of one update looked at.
struct HealthInput {
  BeamFit fit;            // at the estimate
  double spread_m = 0.0;  // x-y spread of all particles
  int hypotheses = 1;     // significant clusters
};

class EstimateHealth {
 public:
  explicit EstimateHealth(const HealthParams& params);
  // The status after one more update.
  EstimateStatus Update(const HealthInput& input);
  EstimateStatus status() const { return status_; }
  // Whether this fit counts as bad (exposed for diagnostics and tests).
  bool BadFit(const BeamFit& fit) const;
  const HealthParams& params() const { return params_; }

 private:
  HealthParams params_;
  EstimateStatus status_ = EstimateStatus::kUncertain;
  bool lost_ = false;
  int bad_in_a_row_ = 0;
  int good_in_a_row_ = 0;
};

}  // namespace simloc
