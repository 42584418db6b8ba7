// ActiveTiltPolicy: the active-MCL paper's sensing policy (Sec. 4). After every filter update it computes the
// expected information gain of every tilt of its action set over the particle clusters
// (localizer/active/expected_information_gain.h) with the model that weighs the particles, and asks for the tilt
// of the largest gain (Eq. 6); the pan/tilt unit then moves there at its own rate. Before the first update, and
// when the model is unknown, it asks for `initial_tilt_rad`. Tilts follow the project's convention: positive
// turns the beam plane down.
#pragma once

#include <vector>

#include "localizer/active/expected_information_gain.h"
#include "localizer/mcl/sensing_policy.h"

namespace simloc {

struct ActiveTiltParams {
  // The action set A [rad]; default 11 tilts from 20 deg up (-20) to 10 deg down (+10) in 3 deg steps.
  std::vector<double> tilts_rad = DefaultTilts();
  double initial_tilt_rad = 0.0;
  LaserGeometry laser;
  InformationGainParams gain;
  // Evaluate the gains with every particle at the cloud's mean roll and pitch (WithSharedAttitude). Right when
  // the filter takes roll and pitch from the IMU with fresh per-particle noise each update (the default terrain
  // follower): otherwise the gain rewards downward tilts for telling that noise apart (docs/active.md).
  bool shared_attitude = true;
  static std::vector<double> DefaultTilts();
  void ValidateOrThrow() const;
};

class ActiveTiltPolicy final : public SensingPolicy {
 public:
  explicit ActiveTiltPolicy(const ActiveTiltParams& params);
  std::string Name() const override { return "active_tilt"; }
  void AddDiagnostics(UpdateDiagnostics& diagnostics) const override;
  // The last decision's gains (empty before the first one).
  const InformationGainResult& last_result() const { return last_; }

 protected:
  SensingRequest Choose(const SensingContext& context) override;

 private:
  ActiveTiltParams params_;
  InformationGainResult last_;
  int last_choice_ = -1;
  double last_ms_ = 0.0;
};

}  // namespace simloc
