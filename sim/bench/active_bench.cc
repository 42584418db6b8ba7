// The active-MCL decision benchmark (see active_bench.h).
#include "sim/bench/active_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/clustering.h"
#include "localizer/filter/motion_model.h"

namespace simloc::sim {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Process CPU time (all threads) [ms]: under load, the figure that wall clock hides.
double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

std::vector<double> DefaultTilts() {
  std::vector<double> t;
  for (int deg = -20; deg <= 10; deg += 3) t.push_back(deg * M_PI / 180.0);
  return t;
}

// compare_old: the old path of a decision (see ActiveBenchParams::compare_old).
InformationGainParams OldPath(InformationGainParams gp) {
  gp.fused_action_scoring = false;
  return gp;
}

// compare_old: the old path's CPU times and how its decisions compare with the new path's.
class OldPathMeter {
 public:
  void Add(const InformationGainResult& old_r, double old_cpu_ms, const InformationGainResult& new_r) {
    cpu_ms_.push_back(old_cpu_ms);
    bool identical = old_r.entropy_nats == new_r.entropy_nats && old_r.actions.size() == new_r.actions.size();
    for (std::size_t a = 0; identical && a < old_r.actions.size(); ++a)
      identical = old_r.actions[a].expected_gain_nats == new_r.actions[a].expected_gain_nats;
    for (std::size_t a = 0; a < std::min(old_r.actions.size(), new_r.actions.size()); ++a) {
      const double o = old_r.actions[a].expected_gain_nats, n = new_r.actions[a].expected_gain_nats;
      if (o != n) c_.gain_rel_diff_max = std::max(c_.gain_rel_diff_max, std::abs(n - o) / std::max(std::abs(o), 1e-300));
    }
    c_.identical += identical;
    c_.same_choice += ArgMaxGain(old_r.actions) == ArgMaxGain(new_r.actions);
    ++c_.decisions;
  }
  OldPathComparison Finish() const {
    OldPathComparison c = c_;
    if (c.decisions > 0) c.old_cpu_ms = Median(cpu_ms_);
    return c;
  }

 private:
  std::vector<double> cpu_ms_;
  OldPathComparison c_;
};

}  // namespace

void ActiveBenchParams::ValidateOrThrow() const {
  if (particles.empty()) throw InputError("<command line>", 0, "--particles", "give at least one particle count");
  for (int n : particles)
    if (n <= 0) throw InputError("<command line>", 0, "--particles", "must be positive");
  if (poses < 1) throw InputError("<command line>", 0, "--poses", "must be positive");
  if (!(cloud_sigma_xy_m >= 0.0 && cloud_sigma_xy_m <= 10.0))
    throw InputError("<command line>", 0, "--cloud-sigma-xy", "must be in [0, 10] m");
  if (!(cloud_sigma_yaw_rad >= 0.0 && cloud_sigma_yaw_rad <= 3.2))
    throw InputError("<command line>", 0, "--cloud-sigma-yaw-deg", "must be in [0, 180] deg");
  if (distinct_particles < 0) throw InputError("<command line>", 0, "--distinct", "must be >= 0");
  if (!(attitude_sigma_rad >= 0.0 && attitude_sigma_rad <= 0.2))
    throw InputError("<command line>", 0, "--attitude-sigma-deg", "must be in [0, 11] deg");
  laser.ValidateOrThrow();
  gain.ValidateOrThrow();
  beam.ValidateOrThrow();
}

ActiveBenchResult RunActiveBench(std::shared_ptr<const Map> map, const ActiveBenchParams& p,
                                 const std::function<void(const ActiveBenchCase&)>& on_case) {
  p.ValidateOrThrow();
  const MachineLoadMeter meter;
  const std::vector<double> tilts = p.tilts_rad.empty() ? DefaultTilts() : p.tilts_rad;
  const BeamModel model(map, p.beam);
  std::mt19937_64 rng(p.seed);
  // The attitude noise has its own stream, so clouds with and without it stand at the same poses.
  std::mt19937_64 attitude_rng(p.seed ^ 0x9e3779b97f4a7c15ULL);
  const MapBounds b = map->Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uyaw(-M_PI, M_PI);
  auto drivable = [&](double& x, double& y, double& z) {
    for (int tries = 0; tries < 100000; ++tries) {
      x = ux(rng);
      y = uy(rng);
      const auto g = map->GroundHeights(x, y);
      if (g.empty()) continue;
      z = g.front();
      return true;
    }
    throw InputError("", 0, "map", "the map has no drivable cell to benchmark on");
  };
  ActiveBenchResult result;
  result.actions = static_cast<int>(tilts.size());
  for (int n : p.particles) {
    ActiveBenchCase c;
    c.particles = n;
    c.global = n > p.tracking_max_particles;
    std::vector<double> clustering, casting, scoring, total, exact_total, covered, clusters_n, abs_err, loss, cpu,
        exact_cpu, refined, poses_cast, distinct_cast;
    OldPathMeter old_fast, old_exact;
    const std::size_t A = tilts.size();
    c.exact_choices.assign(A, 0);
    c.fast_choices.assign(A, 0);
    c.exact_gain_mean.assign(A, 0.0);
    c.return_share.assign(A, 0.0);
    c.ground_share.assign(A, 0.0);
    int beam_poses = 0;
    int same = 0, compared = 0;
    double abs_err_max = 0.0;
    for (int pose = 0; pose < p.poses; ++pose) {
      ParticleSet s;
      s.Resize(n);
      double x0, y0, z0;
      drivable(x0, y0, z0);
      const double yaw0 = uyaw(rng);
      const Eigen::Vector2d rp0 =
          p.level_attitude ? Eigen::Vector2d::Zero() : TerrainRollPitch(*map, x0, y0, z0, yaw0, 0.25);
      std::normal_distribution<double> nxy(0.0, std::max(p.cloud_sigma_xy_m, 1e-9)),
          nyaw(0.0, std::max(p.cloud_sigma_yaw_rad, 1e-9)), natt(0.0, std::max(p.attitude_sigma_rad, 1e-12));
      for (int i = 0; i < n; ++i) {
        if (!c.global && p.distinct_particles > 0 && i >= p.distinct_particles) {
          s.Set(i, s.Get(i % p.distinct_particles));  // a copy, as resampling makes them
          continue;
        }
        double x, y, z, yaw;
        if (c.global) {
          drivable(x, y, z);
          yaw = uyaw(rng);
        } else {
          x = x0 + nxy(rng);
          y = y0 + nxy(rng);
          const auto g = map->GroundHeights(x, y);
          z = g.empty() ? z0 : g.front();
          yaw = yaw0 + nyaw(rng);
        }
        double roll = 0.0, pitch = 0.0;
        if (!c.global && !p.level_attitude) {
          roll = rp0[0] + (p.attitude_sigma_rad > 0.0 ? natt(attitude_rng) : 0.0);
          pitch = rp0[1] + (p.attitude_sigma_rad > 0.0 ? natt(attitude_rng) : 0.0);
        }
        s.Set(i, Particle{x, y, z, roll, pitch, yaw, 0});
      }
      const std::vector<double> w(n, 1.0 / n);
      if (p.shared_attitude) s = WithSharedAttitude(s, w);
      auto t0 = Clock::now();
      const auto clusters = ClusterParticles(s, w, ClusteringParams{});
      clustering.push_back(MsSince(t0));
      clusters_n.push_back(static_cast<double>(clusters.size()));
      InformationGainParams fast = p.gain;
      fast.mode = InformationGainParams::Mode::kFast;
      // One decision with `gp`: its result, CPU time and wall time.
      struct Decision {
        InformationGainResult r;
        double cpu_ms = 0.0, wall_ms = 0.0;
      };
      auto decide = [&](const InformationGainParams& gp) {
        const auto w0 = Clock::now();
        const double c0 = CpuMs();
        Decision d{ExpectedInformationGains(s, w, clusters, *map, model, p.laser, tilts, gp)};
        d.cpu_ms = CpuMs() - c0;
        d.wall_ms = MsSince(w0);
        return d;
      };
      // compare_old: the same decision the old way first, then compared with the new one.
      auto decide_compared = [&](const InformationGainParams& gp, OldPathMeter& meter) {
        std::optional<Decision> old_d;
        if (p.compare_old) old_d = decide(OldPath(gp));
        Decision d = decide(gp);
        if (old_d) meter.Add(old_d->r, old_d->cpu_ms, d.r);
        return d;
      };
      const Decision df = decide_compared(fast, old_fast);
      const InformationGainResult& rf = df.r;
      const double decision_ms = df.wall_ms;
      cpu.push_back(df.cpu_ms);
      distinct_cast.push_back(rf.distinct_casting_poses);
      refined.push_back(rf.refined_particles);
      poses_cast.push_back(rf.casting_poses);
      ++c.fast_choices[ArgMaxGain(rf.actions)];
      if (!c.global) {
        // What each action's beams see from the cloud's true pose: returns, and returns from the ground.
        const Eigen::Isometry3d T_world_base = MakePose(x0, y0, z0, rp0[0], rp0[1], yaw0);
        const double z_max = std::min(p.beam.max_range_m, p.laser.max_range_m);
        for (std::size_t a = 0; a < A; ++a) {
          const BeamSet beams = ActionBeams(p.laser, tilts[a], p.gain.beams_per_action);
          int returns = 0, ground = 0;
          for (std::size_t b = 0; b < beams.size(); ++b) {
            const Eigen::Vector3d o = T_world_base * beams.origin_base_m[b];
            const Eigen::Vector3d d = T_world_base.linear() * beams.direction_base[b];
            const auto r = map->Cast(o, d, z_max);
            if (!r || *r >= z_max) continue;
            ++returns;
            const Eigen::Vector3d hit = o + *r * d;
            for (double g : map->GroundHeights(hit.x(), hit.y()))
              if (hit.z() - g > -p.ground_tolerance_m && hit.z() - g < p.ground_tolerance_m) {
                ++ground;
                break;
              }
          }
          c.return_share[a] += static_cast<double>(returns) / beams.size();
          c.ground_share[a] += static_cast<double>(ground) / beams.size();
        }
        ++beam_poses;
      }
      casting.push_back(rf.casting_ms);
      scoring.push_back(rf.scoring_ms);
      total.push_back(clustering.back() + decision_ms);
      covered.push_back(rf.covered_weight);
      if (n <= p.exact_max_particles) {
        InformationGainParams exact = p.gain;
        exact.mode = InformationGainParams::Mode::kExact;
        const Decision de = decide_compared(exact, old_exact);
        const InformationGainResult& re = de.r;
        exact_total.push_back(clustering.back() + de.wall_ms);
        exact_cpu.push_back(de.cpu_ms);
        const int af = ArgMaxGain(rf.actions), ae = ArgMaxGain(re.actions);
        ++c.exact_choices[ae];
        for (std::size_t a = 0; a < A; ++a) c.exact_gain_mean[a] += re.actions[a].expected_gain_nats;
        same += af == ae;
        ++compared;
        loss.push_back(re.actions[ae].expected_gain_nats - re.actions[af].expected_gain_nats);
        for (std::size_t a = 0; a < tilts.size(); ++a) {
          const double e = std::abs(rf.actions[a].expected_gain_nats - re.actions[a].expected_gain_nats);
          abs_err.push_back(e);
          abs_err_max = std::max(abs_err_max, e);
        }
      }
    }
    c.decisions = static_cast<int>(total.size());
    c.clustering_ms = Median(clustering);
    c.casting_ms = Median(casting);
    c.scoring_ms = Median(scoring);
    c.total_ms = Median(total);
    c.cpu_ms = Median(cpu);
    c.exact_cpu_ms = Median(exact_cpu);
    double rs = 0.0, ps = 0.0;
    for (std::size_t i = 0; i < refined.size(); ++i) rs += refined[i], ps += poses_cast[i];
    c.refined_particles_mean = rs / refined.size();
    c.casting_poses_mean = ps / poses_cast.size();
    double ds = 0.0;
    for (double d : distinct_cast) ds += d;
    c.distinct_casting_poses_mean = ds / distinct_cast.size();
    c.fast_vs_old = old_fast.Finish();
    c.exact_vs_old = old_exact.Finish();
    for (std::size_t a = 0; a < A; ++a) {
      if (compared > 0) c.exact_gain_mean[a] /= compared;
      if (beam_poses > 0) c.return_share[a] /= beam_poses, c.ground_share[a] /= beam_poses;
    }
    double cm = 0.0, cw = 0.0;
    for (std::size_t i = 0; i < clusters_n.size(); ++i) cm += clusters_n[i], cw += covered[i];
    c.clusters_mean = cm / clusters_n.size();
    c.covered_weight_mean = cw / covered.size();
    if (compared > 0) {
      c.exact_decisions = compared;
      c.exact_total_ms = Median(exact_total);
      c.same_action_share = static_cast<double>(same) / compared;
      double s = 0.0;
      for (double e : abs_err) s += e;
      c.gain_abs_error_mean = s / abs_err.size();
      c.gain_abs_error_max = abs_err_max;
      s = 0.0;
      for (double l : loss) s += l;
      c.chosen_gain_loss_mean = s / loss.size();
    }
    if (on_case) on_case(c);
    result.cases.push_back(c);
  }
  result.load = meter.Finish();
  return result;
}

}  // namespace simloc::sim
