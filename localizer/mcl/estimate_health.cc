// The status rules of EstimateHealth.
#include "localizer/mcl/estimate_health.h"

#include <cmath>

#include "localizer/common/input_error.h"

namespace simloc {

void HealthParams::ValidateOrThrow() const {
  auto fail = [](const char* key, const char* why) { throw InputError("", 0, key, why); };
  if (!(max_log_likelihood_deficit > 0.0) || !std::isfinite(max_log_likelihood_deficit))
    fail("health.max_log_likelihood_deficit", "must be a finite number > 0");
  if (!(min_hit_share >= 0.0 && min_hit_share <= 1.0)) fail("health.min_hit_share", "must be in [0, 1]");
  if (lost_after_bad_updates < 1) fail("health.lost_after_bad_updates", "must be >= 1");
  if (recover_after_good_updates < 1) fail("health.recover_after_good_updates", "must be >= 1");
  if (!(max_tracking_spread_m > 0.0)) fail("health.max_tracking_spread_m", "must be > 0");
  if (!(significant_cluster_weight > 0.0 && significant_cluster_weight <= 1.0))
    fail("health.significant_cluster_weight", "must be in (0, 1]");
  if (!(hypothesis_separation_m >= 0.0)) fail("health.hypothesis_separation_m", "must be >= 0");
}

EstimateHealth::EstimateHealth(const HealthParams& params) : params_(params) { params_.ValidateOrThrow(); }

bool EstimateHealth::BadFit(const BeamFit& fit) const {
  if (fit.beams == 0) return false;  // nothing measured: no evidence either way
  // NaN comparisons are false: a model that cannot tell its expectation or hit share is judged on the rest.
  if (fit.mean_log_likelihood < fit.expected_mean_log_likelihood - params_.max_log_likelihood_deficit) return true;
  return fit.hit_share < params_.min_hit_share;
}

EstimateStatus EstimateHealth::Update(const HealthInput& input) {
  const bool agree = input.spread_m <= params_.max_tracking_spread_m && input.hypotheses <= 1;
  // An update without scored beams (all self-hits, say) is no evidence either way: the counts stay.
  if (input.fit.beams == 0) {
  } else if (BadFit(input.fit)) {
    ++bad_in_a_row_;
    good_in_a_row_ = 0;
  } else {
    ++good_in_a_row_;
    bad_in_a_row_ = 0;
  }
  if (lost_) {
    lost_ = good_in_a_row_ < params_.recover_after_good_updates;
  } else {
    // Disagreeing particles with a bad best hypothesis are still searching (a global start): uncertain.
    lost_ = agree && bad_in_a_row_ >= params_.lost_after_bad_updates;
  }
  status_ = lost_ ? EstimateStatus::kLost : agree ? EstimateStatus::kTracking : EstimateStatus::kUncertain;
  return status_;
}

}  // namespace simloc
