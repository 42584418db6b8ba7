// Pictures of a closed-loop run: trajectory.png through OpenCV, error.png and convergence.png through gnuplot.
#include "sim/evaluation/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "localizer/common/atomic_file.h"
#include "localizer/common/pose.h"
#include "sim/evaluation/internal/format_fixed.h"

namespace simloc::sim {

using internal::Fixed;

namespace {

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Colours of the localizer's status in the pictures: the estimate's red when tracking, orange when uncertain,
// magenta when lost. One RGB table for OpenCV (as BGR) and gnuplot (as hex).
uint32_t StatusRgb(EstimateStatus status) {
  constexpr uint32_t kRgb[] = {0xe60000, 0xff9600, 0xdc00dc};  // in EstimateStatus order
  return kRgb[static_cast<int>(status)];
}
cv::Scalar StatusBgr(EstimateStatus status) {
  const uint32_t rgb = StatusRgb(status);
  return cv::Scalar(rgb & 0xff, (rgb >> 8) & 0xff, (rgb >> 16) & 0xff);
}
std::string StatusRgbHex(EstimateStatus status) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%06x", static_cast<unsigned>(StatusRgb(status)));
  return hex;
}

}  // namespace

void WriteTrajectoryPng(const std::filesystem::path& file, const Map& map, const RunTrajectories& t) {
  const MapBounds b = map.Bounds();
  const double w_m = b.max_x_m - b.min_x_m, h_m = b.max_y_m - b.min_y_m;
  if (!(w_m > 0 && h_m > 0)) return;
  const double px_per_m = std::clamp(1600.0 / std::max(w_m, h_m), 2.0, 50.0);
  const int cols = std::max(1, static_cast<int>(w_m * px_per_m)), rows = std::max(1, static_cast<int>(h_m * px_per_m));
  // Background: the map's drivable surfaces shaded by height, non-drivable cells dark, multi-level cells blue.
  std::vector<double> top(static_cast<std::size_t>(cols) * rows, std::nan(""));
  std::vector<uint8_t> levels(top.size(), 0);
  double zmin = 1e300, zmax = -1e300;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double x = b.min_x_m + (c + 0.5) / px_per_m, y = b.max_y_m - (r + 0.5) / px_per_m;
      const std::vector<double> g = map.GroundHeights(x, y);
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      levels[i] = static_cast<uint8_t>(std::min<std::size_t>(g.size(), 255));
      if (!g.empty()) {
        top[i] = g.front();
        zmin = std::min(zmin, g.front());
        zmax = std::max(zmax, g.front());
      }
    }
  cv::Mat img(rows, cols, CV_8UC3);
  const double zspan = zmax > zmin ? zmax - zmin : 1.0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      cv::Vec3b& px = img.at<cv::Vec3b>(r, c);
      if (levels[i] == 0) {
        px = cv::Vec3b(50, 50, 50);
      } else {
        const auto g = static_cast<uint8_t>(150 + 90 * (top[i] - zmin) / zspan);
        px = levels[i] > 1 ? cv::Vec3b(230, static_cast<uint8_t>(g * 0.7), static_cast<uint8_t>(g * 0.7))
                           : cv::Vec3b(g, g, g);
      }
    }
  auto to_px = [&](const Eigen::Vector3d& p) {
    return cv::Point(static_cast<int>((p.x() - b.min_x_m) * px_per_m), static_cast<int>((b.max_y_m - p.y()) * px_per_m));
  };
  auto draw = [&](const std::vector<StampedPose>& traj, const cv::Scalar& bgr, int thickness) {
    std::vector<cv::Point> pts;
    for (const auto& p : traj) pts.push_back(to_px(p.T_world_base.translation()));
    if (pts.size() >= 2) cv::polylines(img, pts, false, bgr, thickness, cv::LINE_AA);
  };
  draw(t.odometry, cv::Scalar(255, 120, 0), 1);     // blue
  draw(t.ground_truth, cv::Scalar(0, 170, 0), 2);         // green
  // The estimate in the colour of the localizer's own status at the time (before the first update: uncertain).
  std::size_t k = 0;
  for (std::size_t i = 1; i < t.estimates.size(); ++i) {
    while (k < t.statuses.size() && t.statuses[k].stamp_s <= t.estimates[i].stamp_s) ++k;
    const EstimateStatus status = k == 0 ? EstimateStatus::kUncertain : t.statuses[k - 1].status;
    cv::line(img, to_px(t.estimates[i - 1].T_world_base.translation()),
             to_px(t.estimates[i].T_world_base.translation()), StatusBgr(status), 1, cv::LINE_AA);
  }
  if (!t.ground_truth.empty()) cv::circle(img, to_px(t.ground_truth.front().T_world_base.translation()), 5, cv::Scalar(0, 170, 0), 2);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(img, "ground truth", cv::Point(10, 20), font, 0.5, cv::Scalar(0, 170, 0), 1, cv::LINE_AA);
  cv::putText(img, "estimate:", cv::Point(10, 40), font, 0.5, StatusBgr(EstimateStatus::kTracking), 1, cv::LINE_AA);
  cv::putText(img, "tracking", cv::Point(95, 40), font, 0.5, StatusBgr(EstimateStatus::kTracking), 1, cv::LINE_AA);
  cv::putText(img, "uncertain", cv::Point(175, 40), font, 0.5, StatusBgr(EstimateStatus::kUncertain), 1, cv::LINE_AA);
  cv::putText(img, "lost", cv::Point(265, 40), font, 0.5, StatusBgr(EstimateStatus::kLost), 1, cv::LINE_AA);
  cv::putText(img, "odometry", cv::Point(10, 60), font, 0.5, cv::Scalar(255, 120, 0), 1, cv::LINE_AA);
  // The temporary keeps the .png extension: OpenCV picks the encoder from it.
  const std::filesystem::path tmp = UniqueTempPath(file, /*keep_extension=*/true);
  if (!cv::imwrite(tmp.string(), img)) throw std::runtime_error("cannot write " + tmp.string());
  CommitTempFile(tmp, file);
}

void WritePlots(const std::filesystem::path& out_dir, const std::string& title, const LocalizationMetrics& metrics,
                const std::vector<UpdateDiagnostics>& diagnostics, std::ostream* log) {
  {
    std::ofstream e(out_dir / "errors.dat");
    e << "# t_s position_error_m yaw_error_deg\n";
    for (std::size_t i = 0; i < metrics.position_error_m.size(); ++i)
      e << Fixed(metrics.estimate_stamps_s[i], 4) << " " << Fixed(metrics.position_error_m[i], 5) << " "
        << Fixed(RadToDeg(metrics.yaw_error_rad[i]), 5) << "\n";
    std::ofstream c(out_dir / "convergence.dat");
    c << "# update convergence_rate ess_fraction entropy\n";
    for (std::size_t i = 0; i < diagnostics.size(); ++i) {
      const UpdateDiagnostics& d = diagnostics[i];
      const double rate = i < metrics.convergence_rate.size() ? metrics.convergence_rate[i] : 0.0;
      c << d.update_index << " " << Fixed(rate, 5) << " "
        << Fixed(d.num_particles > 0 ? d.effective_sample_size / d.num_particles : 0.0, 5) << " "
        << Fixed(d.weight_entropy, 5) << "\n";
    }
  }
  const std::filesystem::path script = out_dir / "plots.gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 1000,500 noenhanced\n"
      << "set grid\n"
      << "set output '" << (out_dir / "error.png").string() << "'\n"
      << "set title '" << title << ": localization error'\n"
      << "set xlabel 'time [s]'\nset ylabel 'position error [m]'\nset y2label 'yaw error [deg]'\n"
      << "set ytics nomirror\nset y2tics\n";
    // Background bands: the localizer's own status from each update to the next (legend in the title).
    int band = 0;
    for (std::size_t i = 0; i < diagnostics.size();) {
      std::size_t j = i + 1;
      while (j < diagnostics.size() && diagnostics[j].status == diagnostics[i].status) ++j;
      const double to_s = j < diagnostics.size()                   ? diagnostics[j].stamp_s
                          : metrics.estimate_stamps_s.empty() ? diagnostics.back().stamp_s
                                                              : std::max(diagnostics.back().stamp_s,
                                                                         metrics.estimate_stamps_s.back());
      g << "set object " << ++band << " rect from " << Fixed(diagnostics[i].stamp_s, 4) << ", graph 0 to "
        << Fixed(to_s, 4) << ", graph 1 behind fillcolor rgb '" << StatusRgbHex(diagnostics[i].status)
        << "' fillstyle transparent solid 0.15 noborder\n";
      i = j;
    }
    if (band > 0)
      g << "set title '" << title << ": localization error (background: status, red tracking, orange "
        << "uncertain, magenta lost)'\n";
    g << "plot '" << (out_dir / "errors.dat").string() << "' using 1:2 with lines title 'position [m]', '' using 1:3 "
      << "axes x1y2 with lines title 'yaw [deg]'\n"
      << "unset object\nunset y2label\nunset y2tics\nset ytics mirror\n"
      << "set output '" << (out_dir / "convergence.png").string() << "'\n"
      << "set title '" << title << ": convergence'\n"
      << "set xlabel 'update'\nset ylabel 'share'\nset yrange [0:1.05]\n"
      << "plot '" << (out_dir / "convergence.dat").string() << "' using 1:2 with lines title 'R (particles within 1 m)', "
      << "'' using 1:3 with lines title 'ESS / N'\n";
  }
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    if (log) *log << "warning: gnuplot not found; error.png and convergence.png not written (data: errors.dat, "
                     "convergence.dat, plots.gp)\n";
    return;
  }
  const std::string cmd = "gnuplot '" + script.string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    // pngcairo may be missing in minimal builds: retry with the plain png terminal.
    std::string text = ReadAll(script);
    text.replace(text.find("pngcairo"), 8, "png");
    std::ofstream(script) << text;
    if (std::system(cmd.c_str()) != 0 && log)
      *log << "warning: gnuplot failed on " << script.string() << "; error.png and convergence.png not written\n";
  }
}

}  // namespace simloc::sim
