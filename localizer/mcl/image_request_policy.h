// ImageRequestPolicy: a sensing policy that asks for one camera image on top of a passive policy's tilt or
// sweep whenever its owner (the coarse-to-fine localizer) arms it; the owner decides from the update's ESS and
// weight entropy (ImageTriggerParams) before the policy decides. Each armed decision is a new request (new id),
// so the robot takes one image per trigger.
#pragma once

#include <memory>

#include "localizer/mcl/sensing_policy.h"

namespace simloc {

// When to ask for an image, from one update's diagnostics (the paper, Sec. IV: "when the ESS falls below a
// threshold or the information entropy changes greatly").
struct ImageTriggerParams {
  double ess_fraction = 0.5;        // ESS < this * N (0 disables)
  double entropy_change_nats = 0.7; // |H_k - H_(k-1)| > this (0 disables)
  int min_updates_between = 3;      // at least this many updates between two image requests
  // The health signal (PoseEstimate::status, estimate_health.h) gates both tests: while it says `tracking`
  // (the beams fit the map at the estimate and the particles agree) no image is asked for, because the
  // converged (tracking) model's full-strength likelihood keeps the ESS below 1 % of N in good tracking, so an
  // ESS test alone fires at the cooldown rate (docs/place_recognition.md, "Trigger"). `lost` always asks.
  // true: the paper's tests alone.
  bool while_tracking = false;
  void ValidateOrThrow() const;
};

class ImageRequestPolicy final : public SensingPolicy {
 public:
  explicit ImageRequestPolicy(std::unique_ptr<SensingPolicy> passive) : passive_(std::move(passive)) {}
  std::string Name() const override { return "image_request"; }
  // The next Decide asks for an image (and the one after that does not, unless armed again).
  void Arm() { armed_ = true; }

 protected:
  SensingRequest Choose(const SensingContext& context) override;

 private:
  std::unique_ptr<SensingPolicy> passive_;
  bool armed_ = false;
};

}  // namespace simloc
