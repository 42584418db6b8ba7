// The image request policy.
#include "localizer/mcl/image_request_policy.h"

#include "localizer/common/input_error.h"

namespace simloc {

void ImageTriggerParams::ValidateOrThrow() const {
  if (!(ess_fraction >= 0 && ess_fraction <= 1)) throw InputError("", 0, "ess_fraction", "must be in [0, 1]");
  if (!(entropy_change_nats >= 0)) throw InputError("", 0, "entropy_change_nats", "must be >= 0");
  if (min_updates_between < 1) throw InputError("", 0, "min_updates_between", "must be >= 1");
}

SensingRequest ImageRequestPolicy::Choose(const SensingContext& context) {
  SensingRequest r;
  if (passive_) {
    passive_->Decide(context);
    r = passive_->NextRequest();
  }
  r.capture_image = armed_;
  armed_ = false;
  return r;
}

}  // namespace simloc
