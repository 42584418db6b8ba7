// MeasurementModel: the pluggable seam for p(z | x). The particle filter asks it for the log-likelihood of
// the laser scans of one update for every particle at once, so implementations can batch their ray casts (the
// beam model), look distances up in a field, or use only classified beams (COAG, later) without the filter
// changing.
#pragma once

#include <span>
#include <string>

#include "localizer/common/messages.h"
#include "localizer/common/particle.h"

namespace simloc {

class MeasurementModel {
 public:
  virtual ~MeasurementModel() = default;
  // log p(scans | particle i) -> log_likelihood_out[i]; log_likelihood_out.size() == particles.size(). The
  // scans are those of one update, each expressed in the base frame at the update: scan.T_base_laser already
  // carries the odometry motion between the scan and the update. Implementations must give the same numbers
  // whatever the thread count.
  virtual void LogLikelihoods(std::span<const LaserScan> scans, const ParticleSet& particles,
                              std::span<double> log_likelihood_out) const = 0;
  void LogLikelihoods(const LaserScan& scan, const ParticleSet& particles, std::span<double> log_likelihood_out) const {
    LogLikelihoods(std::span<const LaserScan>(&scan, 1), particles, log_likelihood_out);
  }
  virtual std::string Name() const = 0;
};

}  // namespace simloc
