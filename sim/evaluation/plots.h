// Pictures of a closed-loop run: trajectory.png (OpenCV top view of ground truth, estimate and odometry over
// the map's drivable surfaces; the estimate coloured by the localizer's status) and error.png / convergence.png (gnuplot, from errors.dat and convergence.dat
// written beside them with the script plots.gp; a warning instead when gnuplot is missing).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "localizer/common/localizer.h"
#include "localizer/evaluation/metrics.h"
#include "localizer/map/map.h"

namespace simloc::sim {

// The three world-frame trajectories of a run, and the localizer's status after each update.
struct RunTrajectories {
  std::vector<StampedPose> ground_truth, estimates, odometry;
  std::vector<StatusSample> statuses;
};

// Writes `file` (tmp + rename). Writes nothing for a map with empty bounds; throws std::runtime_error when
// the image cannot be written.
void WriteTrajectoryPng(const std::filesystem::path& file, const Map& map, const RunTrajectories& trajectories);

// errors.dat, convergence.dat and plots.gp into out_dir, then error.png and convergence.png through gnuplot
// (titled with `title`). Problems are warnings to `log` (may be null), never errors.
void WritePlots(const std::filesystem::path& out_dir, const std::string& title, const LocalizationMetrics& metrics,
                const std::vector<UpdateDiagnostics>& diagnostics, std::ostream* log);

}  // namespace simloc::sim
