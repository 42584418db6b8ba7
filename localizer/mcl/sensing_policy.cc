// Request caching and id assignment, and the passive policies.
#include "localizer/mcl/sensing_policy.h"

namespace simloc {

void SensingPolicy::Decide(const SensingContext& context) {
  SensingRequest next = Choose(context);
  if (last_id_ != 0 && next.SameAsk(request_)) return;
  next.id = ++last_id_;
  request_ = next;
}

SensingRequest FixedTiltPolicy::Choose(const SensingContext& /*context*/) {
  SensingRequest r;
  r.tilt_rad = tilt_rad_;
  return r;
}

SensingRequest TiltSweepPolicy::Choose(const SensingContext& /*context*/) {
  SensingRequest r;
  r.sweep = sweep_;
  return r;
}

namespace {
// Asks for nothing (a localizer with no actuator to steer).
class NoSensingPolicy final : public SensingPolicy {
 public:
  std::string Name() const override { return "none"; }

 protected:
  SensingRequest Choose(const SensingContext& /*context*/) override { return {}; }
};
}  // namespace

std::unique_ptr<SensingPolicy> MakePassivePolicy(const SensingRequest& passive) {
  if (passive.sweep) return std::make_unique<TiltSweepPolicy>(*passive.sweep);
  if (passive.tilt_rad) return std::make_unique<FixedTiltPolicy>(*passive.tilt_rad);
  return std::make_unique<NoSensingPolicy>();
}

}  // namespace simloc
