// Localizer: the closed-loop seam. The runner (or a robot driver) pushes sensor messages in, in time order,
// and reads back the pose estimate, what to sense next and per-update diagnostics. Implementations own their
// particle sets; maps are shared read-only.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "localizer/common/messages.h"
#include "localizer/common/particle.h"

namespace simloc {

// One measurement update's diagnostics (Eq. 7 of the coarse-to-fine paper for the entropy). The fields after
// `status` say why the status is what it is (docs/localizer.md, "Health signal"); the optional ones are filled
// by the methods that produce them and stay empty otherwise, so a reader can tell "not run" from 0.
struct UpdateDiagnostics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double stamp_s = 0.0;
  int update_index = 0;
  int num_particles = 0;
  double effective_sample_size = 0.0;
  double weight_entropy = 0.0;
  bool resampled = false;
  bool converged_model = false;  // this update used the converged (tracking) model of MclParams::converged
  double wall_time_ms = 0.0;
  double cpu_time_ms = 0.0;  // process CPU time (all threads) over the same interval as wall_time_ms

  // Health: the status after this update and what it was computed from.
  EstimateStatus status = EstimateStatus::kUncertain;
  int beams = 0;                                    // beams of the update that were scored
  double mean_beam_log_likelihood = kNaN;           // per beam at the estimate [nats]
  double expected_beam_log_likelihood = kNaN;       // its expectation under the model at the estimate [nats]
  double hit_share = kNaN;                          // share of beams the model's hit part explains best
  double spread_m = kNaN;                           // x-y spread of the particles after the update [m]
  int hypotheses = 0;                               // significant clusters (separate hypotheses)

  // Method fields (the next issues fill them).
  std::optional<double> tilt_chosen_rad;            // active sensing: the tilt asked for next
  std::optional<double> expected_information_gain;  // active sensing: of that tilt [nats]
  // Active sensing: the actions' tilts (positive: beam plane down) and their expected gains [nats], in the
  // policy's action order; the prior entropy h(x) [nats]; the decision's wall time [ms] (casts and scores;
  // the clustering it uses is shared with the health signal and timed apart by `simloc bench active`).
  std::vector<double> action_tilts_rad;
  std::vector<double> action_gains_nats;
  std::optional<double> prior_entropy_nats;
  std::optional<double> decision_ms;
  std::optional<bool> recovery_search;  // MCL with `recovery`: a re-initialisation search is on after this update
  std::optional<int> particles_injected;            // Mixture-MCL / place recognition proposals this update
  std::map<int, int> beams_per_class;               // COAG: scored beams per BeamSet label (empty: unlabelled)
};

class Localizer {
 public:
  virtual ~Localizer() = default;

  virtual void OnOdometry(const Odometry& odometry) = 0;
  virtual void OnImu(const Imu& imu) = 0;
  virtual void OnLaserScan(const LaserScan& scan) = 0;
  virtual void OnImage(const Image& /*image*/) {}

  virtual PoseEstimate Estimate() const = 0;
  // What to sense next: a cached decision (made once per update), cheap enough to poll every physics tick. The
  // robot acts on each request id once (messages.h).
  virtual SensingRequest NextRequest() const = 0;
  // Diagnostics of the updates done since the last call, oldest first.
  virtual std::vector<UpdateDiagnostics> TakeDiagnostics() = 0;

  // Called after each update with its diagnostics, the particles (after resampling) and the estimate; for
  // evaluation and visualisation (particle snapshots), never for control.
  using UpdateObserver = std::function<void(const UpdateDiagnostics&, const ParticleSet&, const PoseEstimate&)>;
  virtual void SetUpdateObserver(UpdateObserver /*observer*/) {}
};

}  // namespace simloc
