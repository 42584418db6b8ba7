// The active tilt policy: argmax of the expected information gain over the action set.
#include "localizer/mcl/active_tilt_policy.h"

#include <chrono>
#include <cmath>

#include "localizer/common/input_error.h"

namespace simloc {

std::vector<double> ActiveTiltParams::DefaultTilts() {
  std::vector<double> tilts;
  for (int deg = -20; deg <= 10; deg += 3) tilts.push_back(deg * std::numbers::pi / 180.0);
  return tilts;
}

void ActiveTiltParams::ValidateOrThrow() const {
  if (tilts_rad.empty()) throw InputError("", 0, "tilts_deg", "needs at least one tilt");
  for (double t : tilts_rad)
    if (!std::isfinite(t) || std::abs(t) > 0.5 * std::numbers::pi)
      throw InputError("", 0, "tilts_deg", "every tilt must be in [-90, 90] deg");
  laser.ValidateOrThrow();
  gain.ValidateOrThrow();
}

ActiveTiltPolicy::ActiveTiltPolicy(const ActiveTiltParams& params) : params_(params) { params_.ValidateOrThrow(); }

SensingRequest ActiveTiltPolicy::Choose(const SensingContext& context) {
  SensingRequest r;
  last_choice_ = -1;
  last_ = InformationGainResult{};
  if (context.update_index < 0 || !context.model || context.clusters.empty()) {
    r.tilt_rad = params_.initial_tilt_rad;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (params_.shared_attitude) {
    const ParticleSet shared = WithSharedAttitude(context.particles, context.weights);
    last_ = ExpectedInformationGains(shared, context.weights, context.clusters, context.map, *context.model,
                                     params_.laser, params_.tilts_rad, params_.gain);
  } else {
    last_ = ExpectedInformationGains(context.particles, context.weights, context.clusters, context.map,
                                     *context.model, params_.laser, params_.tilts_rad, params_.gain);
  }
  last_choice_ = ArgMaxGain(last_.actions);
  last_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.tilt_rad = params_.tilts_rad[last_choice_];
  return r;
}

void ActiveTiltPolicy::AddDiagnostics(UpdateDiagnostics& d) const {
  if (last_choice_ < 0) return;
  d.tilt_chosen_rad = last_.actions[last_choice_].tilt_rad;
  d.expected_information_gain = last_.actions[last_choice_].expected_gain_nats;
  d.prior_entropy_nats = last_.entropy_nats;
  d.decision_ms = last_ms_;
  d.action_tilts_rad.clear();
  d.action_gains_nats.clear();
  for (const ActionGain& a : last_.actions) {
    d.action_tilts_rad.push_back(a.tilt_rad);
    d.action_gains_nats.push_back(a.expected_gain_nats);
  }
}

}  // namespace simloc
