// Closed-loop evaluation: localizer construction, recording, metrics, pictures and expectations.
#include "sim/evaluation/run_evaluation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "localizer/common/pose.h"
#include "sim/mapping/map_cache.h"
#include "sim/recording/recorder.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {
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

std::string Fixed(double v, int digits) {
  std::ostringstream ss;
  ss << std::fixed << std::setprecision(digits) << v;
  return ss.str();
}

}  // namespace

std::shared_ptr<const Map> LoadLocalizerMap(const MapSpec& spec, const Scenario& scenario, std::ostream* log) {
  if (!spec.file.empty()) return std::shared_ptr<const Map>(LoadMap(spec.file));
  if (spec.source == "scans")
    throw InputError(scenario.source.string(), 0, "localizer.map.build.source",
                     "building from scans inside `simloc run` is not supported; build it with `simloc map build "
                     "--source scans` and give `file:`");
  if (spec.kind == "mls" && spec.source != "geometry")
    throw InputError(scenario.source.string(), 0, "localizer.map.build.source", "an mls map is built from geometry");
  // Only the aerial survey draws errors; every other map of a world is the same whatever the seed.
  // `build: {world: ...}` builds the map of another world than the one the robot drives in (the wrong map).
  const WorldDescription world = spec.world_file.empty() ? WorldDescription{} : LoadWorld(spec.world_file);
  const WorldDescription& map_world = spec.world_file.empty() ? scenario.world : world;
  const uint64_t seed = spec.kind == "elevation" && spec.source == "aerial" ? map_world.seed : 0;
  return LoadOrBuildMap(map_world, spec.kind, spec.source, spec.cell_m, spec.cache_dir, seed, log);
}

nlohmann::json MetricsJson(const LocalizationMetrics& m, const std::vector<UpdateDiagnostics>& diagnostics) {
  auto round = [](double v) { return std::round(v * 1e6) / 1e6; };
  nlohmann::json per_update = nlohmann::json::array();
  for (std::size_t i = 0; i < diagnostics.size(); ++i) {
    const UpdateDiagnostics& d = diagnostics[i];
    nlohmann::json u = {{"update", d.update_index},
                        {"stamp_s", round(d.stamp_s)},
                        {"particles", d.num_particles},
                        {"ess", round(d.effective_sample_size)},
                        {"entropy", round(d.weight_entropy)},
                        {"resampled", d.resampled},
                        {"converged_model", d.converged_model}};
    if (i < m.convergence_rate.size()) u["convergence_rate"] = round(m.convergence_rate[i]);
    if (i < m.status.per_update.size()) u["status"] = EstimateStatusName(m.status.per_update[i]);
    per_update.push_back(u);
  }
  const StatusMetrics& st = m.status;
  const nlohmann::json status = {
      {"share", {{"tracking", round(st.share_tracking)}, {"uncertain", round(st.share_uncertain)},
                 {"lost", round(st.share_lost)}}},
      {"final", st.final_status ? nlohmann::json(EstimateStatusName(*st.final_status)) : nlohmann::json(nullptr)},
      {"first_lost_update", st.first_lost_update},
      {"first_tracking_update", st.first_tracking_update},
      {"first_tracking_s", round(st.first_tracking_s)},
      {"lost_after_event_updates", st.lost_after_event_updates},
      {"lost_after_event_s", round(st.lost_after_event_s)},
      {"longest_tracking_updates", st.longest_tracking_updates},
      {"tracking_from_update", st.tracking_from_update}};
  return {{"estimates", m.num_estimates},
          {"updates", m.num_updates},
          {"position_error_m",
           {{"mean", round(m.position_error_mean_m)}, {"rms", round(m.position_error_rms_m)},
            {"max", round(m.position_error_max_m)}, {"final", round(m.position_error_final_m)},
            {"mean_converged", round(m.position_error_mean_converged_m)}}},
          {"yaw_error_deg",
           {{"mean", round(RadToDeg(m.yaw_error_mean_rad))}, {"rms", round(RadToDeg(m.yaw_error_rms_rad))},
            {"max", round(RadToDeg(m.yaw_error_max_rad))}, {"final", round(RadToDeg(m.yaw_error_final_rad))},
            {"mean_converged", round(RadToDeg(m.yaw_error_mean_converged_rad))}}},
          {"converged_after_update", m.converged_after_update},
          {"global_success", m.global_success},
          {"success_update", m.success_update},
          {"convergence_rate_final", m.convergence_rate.empty() ? 0.0 : round(m.convergence_rate.back())},
          {"status", status},
          {"per_update", per_update}};
}

double ExpectationMetricValue(const std::string& metric, const LocalizationMetrics& m) {
  if (metric == "position_error_mean_m") return m.position_error_mean_m;
  if (metric == "position_error_rms_m") return m.position_error_rms_m;
  if (metric == "position_error_max_m") return m.position_error_max_m;
  if (metric == "position_error_final_m") return m.position_error_final_m;
  if (metric == "position_error_mean_converged_m") return m.position_error_mean_converged_m;
  if (metric == "yaw_error_mean_deg") return RadToDeg(m.yaw_error_mean_rad);
  if (metric == "yaw_error_rms_deg") return RadToDeg(m.yaw_error_rms_rad);
  if (metric == "yaw_error_max_deg") return RadToDeg(m.yaw_error_max_rad);
  if (metric == "yaw_error_final_deg") return RadToDeg(m.yaw_error_final_rad);
  if (metric == "yaw_error_mean_converged_deg") return RadToDeg(m.yaw_error_mean_converged_rad);
  // Never converged counts as infinitely many updates.
  if (metric == "converged_within_updates")
    return m.converged_after_update < 0 ? std::numeric_limits<double>::infinity() : m.converged_after_update;
  if (metric == "convergence_rate_final") return m.convergence_rate.empty() ? 0.0 : m.convergence_rate.back();
  if (metric == "global_success") return m.global_success ? 1.0 : 0.0;
  if (metric == "updates") return m.num_updates;
  if (metric == "update_wall_time_mean_ms") return m.wall_time_mean_ms;
  // Health (the localizer's own status). "Never" counts as infinitely many updates or seconds.
  const StatusMetrics& st = m.status;
  auto never_is_inf = [](double v) { return v < 0 ? std::numeric_limits<double>::infinity() : v; };
  if (metric == "status_share_tracking") return st.share_tracking;
  if (metric == "status_share_uncertain") return st.share_uncertain;
  if (metric == "status_share_lost") return st.share_lost;
  if (metric == "final_status_tracking") return st.final_status == EstimateStatus::kTracking ? 1.0 : 0.0;
  if (metric == "final_status_uncertain") return st.final_status == EstimateStatus::kUncertain ? 1.0 : 0.0;
  if (metric == "final_status_lost") return st.final_status == EstimateStatus::kLost ? 1.0 : 0.0;
  if (metric == "lost_within_updates") return never_is_inf(st.first_lost_update);
  if (metric == "first_tracking_update") return never_is_inf(st.first_tracking_update);
  if (metric == "first_tracking_s") return never_is_inf(st.first_tracking_s);
  if (metric == "lost_after_event_updates") return never_is_inf(st.lost_after_event_updates);
  if (metric == "lost_after_event_s") return never_is_inf(st.lost_after_event_s);
  if (metric == "tracking_longest_updates") return st.longest_tracking_updates;
  if (metric == "tracking_from_update") return never_is_inf(st.tracking_from_update);
  throw InputError("", 0, metric, "unknown metric");
}

std::vector<ExpectationResult> EvaluateExpectations(const std::vector<Expectation>& expectations,
                                                    const LocalizationMetrics& m) {
  std::vector<ExpectationResult> results;
  for (const Expectation& e : expectations) {
    const double v = ExpectationMetricValue(e.metric, m);
    ExpectationResult r;
    std::ostringstream msg;
    msg << std::setprecision(4);
    if (e.op == Expectation::Op::kEquals) {
      const bool value = v != 0.0;
      r.name = e.metric + " == " + (e.equals_value ? "true" : "false");
      r.ok = value == e.equals_value;
      msg << "measured " << (value ? "true" : "false");
      if (e.metric == "global_success")
        msg << " (R = 1.0 " << (value ? "at update " + std::to_string(m.success_update) : "never reached")
            << " within 15 resampling steps; final R " << (m.convergence_rate.empty() ? 0.0 : m.convergence_rate.back())
            << ")";
    } else {
      const bool is_max = e.op == Expectation::Op::kMax;
      r.name = e.metric + (is_max ? " <= " : " >= ") + Fixed(e.value, 4);
      r.ok = is_max ? v <= e.value : v >= e.value;
      msg << "measured " << v;
      if (!r.ok) {
        const double miss = std::abs(v - e.value);
        msg << ", " << (is_max ? "above" : "below") << " the limit by " << miss;
        if (e.value != 0.0 && std::isfinite(miss)) msg << " (" << std::setprecision(3) << 100.0 * miss / std::abs(e.value) << " %)";
      }
    }
    msg << " [" << e.file << ":" << e.line << "]";
    r.message = msg.str();
    results.push_back(r);
  }
  return results;
}

std::optional<std::pair<LocalizerConfig, std::vector<Expectation>>> ParseEvaluationSections(const Scenario& scenario) {
  if (!scenario.localizer_section) {
    if (scenario.expect_section)
      scenario.expect_section->FailHere("expectations need a `localizer:` section to measure against");
    return std::nullopt;
  }
  LocalizerConfig config = ParseLocalizerConfig(*scenario.localizer_section, scenario);
  std::vector<Expectation> expectations;
  if (scenario.expect_section) expectations = ParseExpectations(*scenario.expect_section);
  return std::pair{std::move(config), std::move(expectations)};
}

std::unique_ptr<ClosedLoopEvaluation> ClosedLoopEvaluation::Create(const Scenario& scenario, std::ostream* log,
                                                                   const EvaluationParams& params) {
  auto sections = ParseEvaluationSections(scenario);
  if (!sections) return nullptr;
  LocalizerConfig config = std::move(sections->first);
  std::vector<Expectation> expectations = std::move(sections->second);
  std::shared_ptr<const Map> map = LoadLocalizerMap(config.map, scenario, log);
  return std::make_unique<ClosedLoopEvaluation>(scenario, std::move(config), std::move(expectations), std::move(map),
                                                params);
}

ClosedLoopEvaluation::ClosedLoopEvaluation(const Scenario& scenario, LocalizerConfig config,
                                           std::vector<Expectation> expectations, std::shared_ptr<const Map> map,
                                           const EvaluationParams& params)
    : scenario_(scenario), config_(std::move(config)), expectations_(std::move(expectations)), map_(std::move(map)),
      params_(params) {
  try {
    localizer_ = std::make_unique<MclLocalizer>(map_, config_.mcl);
  } catch (const InputError& e) {
    // The localizer's own checks (e.g. a region with no drivable ground) point at the scenario section.
    scenario_.localizer_section->Fail(e.key(), e.reason());
  }
  localizer_->SetUpdateObserver([this](const UpdateDiagnostics& d, const ParticleSet& particles,
                                       const PoseEstimate& estimate) {
    diagnostics_.push_back(d);
    statuses_.push_back({d.stamp_s, d.update_index, estimate.status});
    ParticleSnapshot s;
    s.stamp_s = d.stamp_s;
    s.update_index = d.update_index;
    s.resampled = d.resampled;
    const std::size_t n = particles.size();
    std::size_t stride = 1;
    if (snapshot_points_ + n > params_.snapshot_budget_points && n > params_.subsampled_particles) {
      stride = (n + params_.subsampled_particles - 1) / params_.subsampled_particles;
      s.subsampled = true;
    }
    s.positions_m.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride)
      s.positions_m.emplace_back(static_cast<float>(particles.x_m[i]), static_cast<float>(particles.y_m[i]),
                                 static_cast<float>(particles.z_m[i]));
    snapshot_points_ += s.positions_m.size();
    snapshots_.push_back(std::move(s));
  });
}

void ClosedLoopEvaluation::OnGroundTruth(double stamp_s, const Eigen::Isometry3d& T_world_base) {
  if (!ground_truth_.empty() && stamp_s <= ground_truth_.back().stamp_s) {
    ground_truth_.back().T_world_base = T_world_base;  // the same instant logged twice (rate and scan time)
    return;
  }
  ground_truth_.push_back({stamp_s, T_world_base});
}

void ClosedLoopEvaluation::OnOdometry(const Odometry& odometry, const Eigen::Isometry3d& T_world_odom) {
  odometry_world_.push_back({odometry.stamp_s, T_world_odom * odometry.T_odom_base});
}

void ClosedLoopEvaluation::OnEstimate(const PoseEstimate& estimate) {
  if (!estimate.valid) return;
  if (!estimates_.empty() && estimate.stamp_s <= estimates_.back().stamp_s) {
    estimates_.back().T_world_base = estimate.T_world_base;
    return;
  }
  estimates_.push_back({estimate.stamp_s, estimate.T_world_base});
}

std::vector<ExpectationResult> ClosedLoopEvaluation::Finish(const std::filesystem::path& out_dir, std::ostream* log) {
  // Diagnostics also arrive through the observer; drain the localizer's queue so it does not grow.
  localizer_->TakeDiagnostics();
  metrics_ = ComputeMetrics(ground_truth_, estimates_, snapshots_, diagnostics_);
  std::vector<double> event_stamps_s;
  for (const ScenarioEvent& e : scenario_.events) event_stamps_s.push_back(e.at_s);
  metrics_.status = ComputeStatusMetrics(statuses_, event_stamps_s);
  std::filesystem::create_directories(out_dir);
  nlohmann::json metrics = MetricsJson(metrics_, diagnostics_);
  bool subsampled = false;
  for (const auto& s : snapshots_) subsampled = subsampled || s.subsampled;
  metrics["convergence_rate_from_subsampled_snapshots"] = subsampled;
  metrics["map"] = {{"kind", map_->Kind()},
                    {"file", config_.map.file.string()},
                    {"build_kind", config_.map.kind},
                    {"build_source", config_.map.source},
                    {"cell_m", config_.map.cell_m}};
  if (!config_.map.world_file.empty()) metrics["map"]["build_world"] = config_.map.world_file.stem().string();
  metrics["particles"] = config_.mcl.filter.num_particles;
  metrics["init"] = config_.mcl.init == MclParams::InitMode::kTracking ? "tracking" : "global";
  std::vector<ExpectationResult> results = EvaluateExpectations(expectations_, metrics_);
  nlohmann::json expect = nlohmann::json::array();
  for (const auto& r : results) expect.push_back({{"name", r.name}, {"ok", r.ok}, {"message", r.message}});
  metrics["expectations"] = expect;
  WriteFileAtomically(out_dir / "metrics.json", metrics.dump(2) + "\n");
  nlohmann::json timing = {{"update_wall_time_mean_ms", metrics_.wall_time_mean_ms},
                           {"update_wall_time_max_ms", metrics_.wall_time_max_ms},
                           {"updates", metrics_.num_updates},
                           {"particles", config_.mcl.filter.num_particles},
                           {"beams_per_update", config_.mcl.beam.max_beams}};
  WriteFileAtomically(out_dir / "timing.json", timing.dump(2) + "\n");
  if (params_.plots) {
    try {
      WriteTrajectoryPng(out_dir / "trajectory.png");
    } catch (const std::exception& e) {
      if (log) *log << "warning: trajectory.png: " << e.what() << "\n";
    }
    WritePlots(out_dir, log);
  }
  return results;
}

void ClosedLoopEvaluation::WriteTrajectoryPng(const std::filesystem::path& file) const {
  const MapBounds b = map_->Bounds();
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
      const std::vector<double> g = map_->GroundHeights(x, y);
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
  draw(odometry_world_, cv::Scalar(255, 120, 0), 1);     // blue
  draw(ground_truth_, cv::Scalar(0, 170, 0), 2);         // green
  // The estimate in the colour of the localizer's own status at the time (before the first update: uncertain).
  std::size_t k = 0;
  for (std::size_t i = 1; i < estimates_.size(); ++i) {
    while (k < statuses_.size() && statuses_[k].stamp_s <= estimates_[i].stamp_s) ++k;
    const EstimateStatus status = k == 0 ? EstimateStatus::kUncertain : statuses_[k - 1].status;
    cv::line(img, to_px(estimates_[i - 1].T_world_base.translation()), to_px(estimates_[i].T_world_base.translation()),
             StatusBgr(status), 1, cv::LINE_AA);
  }
  if (!ground_truth_.empty()) cv::circle(img, to_px(ground_truth_.front().T_world_base.translation()), 5, cv::Scalar(0, 170, 0), 2);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(img, "ground truth", cv::Point(10, 20), font, 0.5, cv::Scalar(0, 170, 0), 1, cv::LINE_AA);
  cv::putText(img, "estimate:", cv::Point(10, 40), font, 0.5, StatusBgr(EstimateStatus::kTracking), 1, cv::LINE_AA);
  cv::putText(img, "tracking", cv::Point(95, 40), font, 0.5, StatusBgr(EstimateStatus::kTracking), 1, cv::LINE_AA);
  cv::putText(img, "uncertain", cv::Point(175, 40), font, 0.5, StatusBgr(EstimateStatus::kUncertain), 1, cv::LINE_AA);
  cv::putText(img, "lost", cv::Point(265, 40), font, 0.5, StatusBgr(EstimateStatus::kLost), 1, cv::LINE_AA);
  cv::putText(img, "odometry", cv::Point(10, 60), font, 0.5, cv::Scalar(255, 120, 0), 1, cv::LINE_AA);
  const std::string tmp = file.string() + ".tmp.png";
  if (!cv::imwrite(tmp, img)) throw std::runtime_error("cannot write " + tmp);
  std::filesystem::rename(tmp, file);
}

void ClosedLoopEvaluation::WritePlots(const std::filesystem::path& out_dir, std::ostream* log) const {
  {
    std::ofstream e(out_dir / "errors.dat");
    e << "# t_s position_error_m yaw_error_deg\n";
    for (std::size_t i = 0; i < metrics_.position_error_m.size(); ++i)
      e << Fixed(metrics_.estimate_stamps_s[i], 4) << " " << Fixed(metrics_.position_error_m[i], 5) << " "
        << Fixed(RadToDeg(metrics_.yaw_error_rad[i]), 5) << "\n";
    std::ofstream c(out_dir / "convergence.dat");
    c << "# update convergence_rate ess_fraction entropy\n";
    for (std::size_t i = 0; i < diagnostics_.size(); ++i) {
      const UpdateDiagnostics& d = diagnostics_[i];
      const double rate = i < metrics_.convergence_rate.size() ? metrics_.convergence_rate[i] : 0.0;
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
      << "set title '" << scenario_.name << ": localization error'\n"
      << "set xlabel 'time [s]'\nset ylabel 'position error [m]'\nset y2label 'yaw error [deg]'\n"
      << "set ytics nomirror\nset y2tics\n";
    // Background bands: the localizer's own status from each update to the next (legend in the title).
    int band = 0;
    for (std::size_t i = 0; i < statuses_.size();) {
      std::size_t j = i + 1;
      while (j < statuses_.size() && statuses_[j].status == statuses_[i].status) ++j;
      const double to_s = j < statuses_.size()                      ? statuses_[j].stamp_s
                          : metrics_.estimate_stamps_s.empty() ? statuses_.back().stamp_s
                                                               : std::max(statuses_.back().stamp_s,
                                                                          metrics_.estimate_stamps_s.back());
      g << "set object " << ++band << " rect from " << Fixed(statuses_[i].stamp_s, 4) << ", graph 0 to "
        << Fixed(to_s, 4) << ", graph 1 behind fillcolor rgb '" << StatusRgbHex(statuses_[i].status)
        << "' fillstyle transparent solid 0.15 noborder\n";
      i = j;
    }
    if (band > 0)
      g << "set title '" << scenario_.name << ": localization error (background: status, red tracking, orange "
        << "uncertain, magenta lost)'\n";
    g << "plot '" << (out_dir / "errors.dat").string() << "' using 1:2 with lines title 'position [m]', '' using 1:3 "
      << "axes x1y2 with lines title 'yaw [deg]'\n"
      << "unset object\nunset y2label\nunset y2tics\nset ytics mirror\n"
      << "set output '" << (out_dir / "convergence.png").string() << "'\n"
      << "set title '" << scenario_.name << ": convergence'\n"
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
