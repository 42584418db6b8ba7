// Per-event metrics of a run with timed faults and kidnaps (issue 14): for each event, how soon the localizer
// said `lost` after it, how long until it had recovered (the estimate back within a radius of the truth and
// staying there, and its own status back to `tracking` and staying), and the mean position error of the
// estimate and of the odometry alone during the event and after it. "Staying" and "after" end where the next
// event begins (or the run ends), so each event is judged on its own stretch of the run. Pure functions over
// plain data, like metrics.h.
#pragma once

#include <string>
#include <vector>

#include "localizer/evaluation/metrics.h"

namespace simloc {

struct EventSpan {
  std::string kind;         // e.g. teleport, laser_outage
  double at_s = 0.0;
  double duration_s = 0.0;  // 0: an instant event (teleport, odometry jump)
};

struct EventMetricsParams {
  double recovery_radius_m = 1.0;
  double instant_window_s = 5.0;  // an instant event's "during" window: the seconds right after it
};

// Times are seconds; -1 means never. Errors are means over the estimates (odometry samples) in the window, NaN
// when there are none.
struct EventMetrics {
  std::string kind;
  double at_s = 0.0;
  double end_s = 0.0;         // at_s + duration_s (at_s for instant events)
  double during_end_s = 0.0;  // "during": [at_s, during_end_s): end_s, or at_s + instant_window_s
  double next_s = 0.0;        // "after": [during_end_s, next_s): the next event's at_s, or the run's end
  double lost_after_s = -1.0;       // at_s to the first update in [at_s, next_s) that said lost
  double recovered_after_s = -1.0;  // end_s to the first estimate from which all in [end_s, next_s) are in the radius
  double tracking_after_s = -1.0;   // end_s to the first update from which all in [end_s, next_s) said tracking
  double error_during_mean_m = 0.0, error_after_mean_m = 0.0;
  double odometry_error_during_mean_m = 0.0, odometry_error_after_mean_m = 0.0;
  int estimates_during = 0, estimates_after = 0;
};

// `estimates` and `odometry`: ComputeMetrics of the estimates and of the odometry against the truth (their
// estimate_stamps_s and position_error_m); `events` in time order; run_end_s: the run's last instant.
std::vector<EventMetrics> ComputeEventMetrics(const std::vector<EventSpan>& events, const LocalizationMetrics& estimates,
                                              const LocalizationMetrics& odometry,
                                              const std::vector<StatusSample>& statuses, double run_end_s,
                                              const EventMetricsParams& params = {});

}  // namespace simloc
