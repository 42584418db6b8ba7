// The MCL update benchmark (see mcl_bench.h).
#include "sim/bench/mcl_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/particle_filter.h"

namespace simloc::sim {
namespace {

// A scan of `beams` beams over 180 deg cast in the map from T_world_base.
LaserScan CastScan(const Map& map, const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_laser,
                   int beams, double max_range_m) {
  LaserScan scan;
  scan.max_range_m = max_range_m;
  scan.T_base_laser = T_base_laser;
  const Eigen::Isometry3d T_world_laser = T_world_base * T_base_laser;
  for (int i = 0; i < beams; ++i) {
    const double a = -std::numbers::pi / 2 + i * std::numbers::pi / std::max(1, beams - 1);
    scan.angles_rad.push_back(static_cast<float>(a));
    const auto r = map.Cast(T_world_laser.translation(),
                            T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0), max_range_m);
    scan.ranges_m.push_back(static_cast<float>(r.value_or(max_range_m)));
    scan.max_range.push_back(r ? 0 : 1);
  }
  return scan;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

bool Inside(const MapBounds& b, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d t = T.translation();
  return t.x() >= b.min_x_m && t.x() <= b.max_x_m && t.y() >= b.min_y_m && t.y() <= b.max_y_m;
}

}  // namespace

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

BeamModelParams MclBenchParams::DefaultGlobalModel() {
  BeamModelParams p;
  p.max_beams = 40;
  p.sigma_m = 0.5;
  p.log_likelihood_scale = 0.1;
  return p;
}

LikelihoodFieldModelParams MclBenchParams::DefaultTrackingFieldModel() {
  // campus_tracking_field's model (docs/localizer.md, "The likelihood-field model for a whole run").
  LikelihoodFieldModelParams p;
  p.sigma_m = kTrackingFieldSigmaM;
  p.alpha_hit = kTrackingFieldAlphaHit;
  p.alpha_rand = kTrackingFieldAlphaRand;
  p.log_likelihood_scale = kTrackingFieldScale;
  p.max_beams = 181;
  return p;
}

LikelihoodFieldModelParams MclBenchParams::DefaultFieldModel() {
  LikelihoodFieldModelParams p;
  p.max_beams = 40;
  p.sigma_m = 0.5;
  p.log_likelihood_scale = 0.1;
  return p;
}

void MclBenchParams::ValidateOrThrow() const {
  if (particles.empty() && global_particles.empty())
    throw InputError("<command line>", 0, "--particles", "give at least one particle count");
  for (int n : particles)
    if (n <= 0) throw InputError("<command line>", 0, "--particles", "must be positive");
  for (int n : global_particles)
    if (n <= 0) throw InputError("<command line>", 0, "--global-particles", "must be positive");
  if (beams <= 0) throw InputError("<command line>", 0, "--beams", "must be positive");
  if (scan_beams <= 0) throw InputError("<command line>", 0, "--scan-beams", "must be positive");
  if (global_model.max_beams <= 0) throw InputError("<command line>", 0, "--global-beams", "must be positive");
  if (!(tracking_sigma_xy_m >= 0) || !(tracking_sigma_yaw_rad >= 0))
    throw InputError("<command line>", 0, "--tracking-sigma", "must not be negative");
  if (!(global_region.max_x_m > global_region.min_x_m && global_region.max_y_m > global_region.min_y_m))
    throw InputError("<command line>", 0, "--global-region", "needs min_x < max_x and min_y < max_y");
  if (threads <= 0) throw InputError("<command line>", 0, "--threads", "must be positive");
  if (!(max_range_m > 0)) throw InputError("<command line>", 0, "max_range_m", "must be positive");
  if (!(seconds_per_size >= 0)) throw InputError("<command line>", 0, "--seconds", "must not be negative");
  if (min_updates < 1 || max_updates < min_updates)
    throw InputError("<command line>", 0, "updates", "need 1 <= min_updates <= max_updates");
  if (poses < 1) throw InputError("<command line>", 0, "poses", "must be positive");
  global_model.ValidateOrThrow();
  for (const std::string& m : global_models)
    if (m != "beam" && m != "likelihood_field")
      throw InputError("<command line>", 0, "--global-models", "unknown model '" + m + "' (beam, likelihood_field)");
  for (const std::string& m : tracking_models)
    if (m != "beam" && m != "likelihood_field")
      throw InputError("<command line>", 0, "--models", "unknown model '" + m + "' (beam, likelihood_field)");
  if (!particles.empty() && tracking_models.empty())
    throw InputError("<command line>", 0, "--models", "give at least one model for the tracking clouds");
  tracking_field_model.ValidateOrThrow();
  if (!global_particles.empty() && global_models.empty())
    throw InputError("<command line>", 0, "--global-models", "give at least one model for the global clouds");
  field_model.ValidateOrThrow();
}

MclBenchResult RunMclBench(std::shared_ptr<const Map> map, const MclBenchParams& p,
                           const std::function<void(const MclBenchCase&)>& on_case) {
  p.ValidateOrThrow();
  const MachineLoadMeter meter;
  // Random drivable true poses (fixed seed), one scan each.
  std::mt19937_64 rng(p.seed);
  const MapBounds b = map->Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uyaw(-3.14, 3.14);
  std::vector<Eigen::Isometry3d> truths;
  std::vector<LaserScan> scans;
  for (int tries = 0; truths.size() < static_cast<std::size_t>(p.poses) && tries < 100000; ++tries) {
    const double x = ux(rng), y = uy(rng);
    const auto g = map->GroundHeights(x, y);
    if (g.empty()) continue;
    truths.push_back(MakePose(x, y, g.front(), 0, 0, uyaw(rng)));
    scans.push_back(CastScan(*map, truths.back(), p.T_base_laser, p.scan_beams, p.max_range_m));
  }
  if (truths.empty()) throw InputError("", 0, "map", "the map has no drivable cell to benchmark on");
  // The global region clipped to the map (the whole map when they do not overlap); the global cases' scans are
  // taken inside it (all poses when none is).
  MapBounds region{std::max(p.global_region.min_x_m, b.min_x_m), std::max(p.global_region.min_y_m, b.min_y_m),
                   std::min(p.global_region.max_x_m, b.max_x_m), std::min(p.global_region.max_y_m, b.max_y_m)};
  if (!(region.max_x_m > region.min_x_m && region.max_y_m > region.min_y_m)) region = b;
  std::vector<std::size_t> global_truths;
  for (std::size_t k = 0; k < truths.size(); ++k)
    if (Inside(region, truths[k])) global_truths.push_back(k);
  const bool any_inside = !global_truths.empty();
  if (!any_inside)
    for (std::size_t k = 0; k < truths.size(); ++k) global_truths.push_back(k);

  MclBenchResult result;
  result.poses = static_cast<int>(truths.size());
  result.global_poses = any_inside ? static_cast<int>(global_truths.size()) : 0;
  const ImuAttitude imu{true, 0.0, 0.0};

  // The distance fields, built once (timed) when a case uses them; one field when the tracking and the global
  // models ask for the same one.
  auto uses = [](const std::vector<std::string>& models) {
    return std::find(models.begin(), models.end(), "likelihood_field") != models.end();
  };
  auto build_field = [&](const DistanceFieldParams& fp) {
    const double c0 = ProcessCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    auto f = std::make_shared<const DistanceField>(DistanceField::FromMap(*map, fp, p.threads));
    result.field_build_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.field_build_cpu_s += ProcessCpuSeconds() - c0;
    result.field_bytes += f->MemoryBytes();
    return f;
  };
  std::shared_ptr<const DistanceField> field, tracking_field;
  if (!p.global_particles.empty() && uses(p.global_models)) field = build_field(p.field_model.field);
  if (!p.particles.empty() && uses(p.tracking_models)) {
    const DistanceFieldParams& a = p.tracking_field_model.field;
    const DistanceFieldParams& g = p.field_model.field;
    tracking_field = field && a.resolution_m == g.resolution_m && a.truncation_m == g.truncation_m
                         ? field
                         : build_field(a);
  }

  // The cases of one cloud and particle count, one per model, timed update by update in turn (model A's
  // update k, model B's update k, ...), so a machine whose load changes during the run slows them alike. Each
  // model has its own filter with the same seed: the same cloud for the same scan in every model.
  auto run_cases = [&](const std::string& cloud, int n, const std::vector<std::string>& model_names) {
    const bool global = cloud == "global";
    struct Run {
      std::unique_ptr<MeasurementModel> model;
      std::unique_ptr<ParticleFilter> filter;
      double total_ms = 0, predict_ms = 0, max_ms = 0, cpu_total_ms = 0;
      std::vector<double> wall_ms, cpu_ms;
      long beams_total = 0;  // over the updates (the field model scores only returns: it varies by scan)
    };
    std::vector<Run> runs;
    for (const std::string& model_name : model_names) {
      ParticleFilterParams fp;
      fp.num_particles = n;
      fp.seed = 7;
      fp.terrain.use_imu_attitude = true;
      if (global) fp.anneal = {true, 0.1, 10.0, 0.3};  // campus_global's annealing
      Run run;
      if (model_name == "likelihood_field") {
        LikelihoodFieldModelParams fm = global ? p.field_model : p.tracking_field_model;
        if (!global) fm.max_beams = p.beams;
        fm.max_range_m = p.max_range_m;
        fm.threads = p.threads;
        run.model = std::make_unique<LikelihoodFieldModel>(global ? field : tracking_field, fm);
      } else {
        BeamModelParams bp = global ? p.global_model : BeamModelParams{};
        if (!global) bp.max_beams = p.beams;
        bp.max_range_m = p.max_range_m;
        bp.threads = p.threads;
        run.model = std::make_unique<BeamModel>(map, bp);
      }
      run.filter = std::make_unique<ParticleFilter>(map, fp);
      runs.push_back(std::move(run));
    }
    int updates = 0;
    const auto bench_start = std::chrono::steady_clock::now();
    auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - bench_start).count(); };
    const double budget_s = p.seconds_per_size * static_cast<double>(runs.size());
    while (updates < p.min_updates || (elapsed_s() < budget_s && updates < p.max_updates)) {
      // The cloud of this update's scan, drawn afresh (untimed): a corrected and resampled cloud kept for the
      // next scan would be weighed against a scan taken elsewhere.
      const std::size_t k = global ? global_truths[static_cast<std::size_t>(updates) % global_truths.size()]
                                   : static_cast<std::size_t>(updates) % truths.size();
      for (Run& run : runs) {
        ParticleFilter& filter = *run.filter;
        if (global) filter.InitUniform(region, imu);
        else filter.InitGaussian(truths[k], p.tracking_sigma_xy_m, p.tracking_sigma_yaw_rad, imu);
        const BeamSet beams = run.model->SelectBeams(std::span<const LaserScan>(&scans[k], 1));
        run.beams_total += static_cast<long>(beams.size());
        const double c0 = ProcessCpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        filter.Predict(OdometryIncrement{0.0, 0.0, 0.0}, imu);
        const auto t1 = std::chrono::steady_clock::now();
        filter.Correct(*run.model, beams);
        const auto t2 = std::chrono::steady_clock::now();
        const double cpu = 1000.0 * (ProcessCpuSeconds() - c0);
        run.cpu_total_ms += cpu;
        run.cpu_ms.push_back(cpu);
        const double ms = std::chrono::duration<double, std::milli>(t2 - t0).count();
        run.total_ms += ms;
        run.wall_ms.push_back(ms);
        run.predict_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
        run.max_ms = std::max(run.max_ms, ms);
      }
      ++updates;
    }
    for (std::size_t m = 0; m < runs.size(); ++m) {
      const Run& run = runs[m];
      MclBenchCase c;
      c.cloud = cloud;
      c.model = model_names[m];
      c.particles = n;
      c.beams = static_cast<int>(std::lround(static_cast<double>(run.beams_total) / updates));
      c.updates = updates;
      c.mean_ms = run.total_ms / updates;
      c.median_ms = Median(run.wall_ms);
      c.max_ms = run.max_ms;
      c.cpu_ms = run.cpu_total_ms / updates;
      c.cpu_median_ms = Median(run.cpu_ms);
      c.predict_ms = run.predict_ms / updates;
      const double rays = static_cast<double>(n) * static_cast<double>(run.beams_total) / updates;
      c.correct_rays_per_s = c.mean_ms > c.predict_ms ? rays / ((c.mean_ms - c.predict_ms) / 1000.0) : 0.0;
      for (const MclBenchCase& first : result.cases)
        if (first.cloud == cloud && first.model == c.model) {
          c.time_per_particle_vs_first = (c.mean_ms / first.mean_ms) / (static_cast<double>(n) / first.particles);
          break;
        }
      result.cases.push_back(c);
      if (on_case) on_case(c);
    }
  };
  for (int n : p.particles) run_cases("tracking", n, p.tracking_models);
  for (int n : p.global_particles) run_cases("global", n, p.global_models);
  result.load = meter.Finish();
  return result;
}

}  // namespace simloc::sim
