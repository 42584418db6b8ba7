// Localizer: the closed-loop seam. The runner (or a robot driver) pushes sensor messages in, in time order,
// and reads back the pose estimate, what to sense next and per-update diagnostics. Implementations own their
// particle sets; maps are shared read-only.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "localizer/common/messages.h"
#include "localizer/common/particle.h"

namespace simloc {

// One measurement update's diagnostics (Eq. 7 of the coarse-to-fine paper for the entropy).
struct UpdateDiagnostics {
  double stamp_s = 0.0;
  int update_index = 0;
  int num_particles = 0;
  double effective_sample_size = 0.0;
  double weight_entropy = 0.0;
  bool resampled = false;
  bool converged_model = false;  // this update used the converged (tracking) model of MclParams::converged
  double wall_time_ms = 0.0;
};

class Localizer {
 public:
  virtual ~Localizer() = default;

  virtual void OnOdometry(const Odometry& odometry) = 0;
  virtual void OnImu(const Imu& imu) = 0;
  virtual void OnLaserScan(const LaserScan& scan) = 0;
  virtual void OnImage(const Image& /*image*/) {}

  virtual PoseEstimate Estimate() const = 0;
  virtual SensingRequest NextRequest() const = 0;
  // Diagnostics of the updates done since the last call, oldest first.
  virtual std::vector<UpdateDiagnostics> TakeDiagnostics() = 0;

  // Called after each update with its diagnostics, the particles (after resampling) and the estimate; for
  // evaluation and visualisation (particle snapshots), never for control.
  using UpdateObserver = std::function<void(const UpdateDiagnostics&, const ParticleSet&, const PoseEstimate&)>;
  virtual void SetUpdateObserver(UpdateObserver /*observer*/) {}
};

}  // namespace simloc
