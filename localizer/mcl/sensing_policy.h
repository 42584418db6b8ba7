// SensingPolicy: what the robot should sense next (tilt, sweep, image), decided once per update from the
// filter state and cached, so that the runner's per-tick NextRequest() is a look-up, not a decision. A policy
// sees the particles, their weights, their clusters and the map; the passive ones here ignore them: a fixed
// tilt (FixedTiltPolicy) and a constant sweep (TiltSweepPolicy). The active tilt choice (expected information
// gain over the clusters) and the camera trigger plug in here. Each changed decision gets a new request id;
// data answering it come back with that id (LaserScan::request_id, Image::request_id).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "localizer/common/localizer.h"
#include "localizer/common/messages.h"
#include "localizer/common/particle.h"
#include "localizer/filter/clustering.h"
#include "localizer/filter/measurement_model.h"
#include "localizer/map/map.h"

namespace simloc {

// The filter state a policy decides from; valid only during the call.
struct SensingContext {
  const ParticleSet& particles;
  std::span<const double> weights;                // normalised, one per particle
  std::span<const ParticleCluster> clusters;      // descending weight
  const Map& map;
  const PoseEstimate& estimate;
  int update_index = -1;  // the update just done; -1 before the first one
  const MeasurementModel* model = nullptr;  // the model the next update weighs with (null: unknown)
};

class SensingPolicy {
 public:
  virtual ~SensingPolicy() = default;
  // Decides what to sense until the next update (called once after every update, and once at the start). A
  // decision asking for the same as the standing request keeps its id; a different one gets the next id.
  void Decide(const SensingContext& context);
  // The cached decision (id 0 before the first Decide).
  const SensingRequest& NextRequest() const { return request_; }
  virtual std::string Name() const = 0;
  // Adds what the last Decide computed (active sensing: every action's gain, the choice, the time) to the
  // diagnostics of the update it followed; default: nothing.
  virtual void AddDiagnostics(UpdateDiagnostics& /*diagnostics*/) const {}

 protected:
  // The policy's choice; its id is ignored (Decide assigns it).
  virtual SensingRequest Choose(const SensingContext& context) = 0;

 private:
  SensingRequest request_;
  uint64_t last_id_ = 0;
};

// Holds one tilt.
class FixedTiltPolicy final : public SensingPolicy {
 public:
  explicit FixedTiltPolicy(double tilt_rad) : tilt_rad_(tilt_rad) {}
  std::string Name() const override { return "fixed_tilt"; }

 protected:
  SensingRequest Choose(const SensingContext& context) override;

 private:
  double tilt_rad_;
};

// Sweeps the tilt back and forth without end.
class TiltSweepPolicy final : public SensingPolicy {
 public:
  explicit TiltSweepPolicy(const TiltSweep& sweep) : sweep_(sweep) {}
  std::string Name() const override { return "tilt_sweep"; }

 protected:
  SensingRequest Choose(const SensingContext& context) override;

 private:
  TiltSweep sweep_;
};

// The passive policy of a request template: a sweep when it has one, else its fixed tilt, else nothing.
std::unique_ptr<SensingPolicy> MakePassivePolicy(const SensingRequest& passive);

}  // namespace simloc
