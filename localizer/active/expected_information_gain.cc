// Expected information gain over clusters (active-MCL Eqs. 6-7), exact and cluster-shared.
#include "localizer/active/expected_information_gain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double XLogX(double x) { return x > 0.0 ? x * std::log(x) : 0.0; }

// The measured twin of an action's beams: ranges z (the model marks those at its max range as no return).
BeamSet Measured(const BeamSet& action, std::span<const float> z) {
  BeamSet m = action;
  for (std::size_t b = 0; b < m.size(); ++b) m.range_m[b] = z[b];
  return m;
}

}  // namespace

Eigen::Isometry3d LaserGeometry::T_base_laser(double tilt_rad) const {
  return T_base_pantilt * Eigen::Isometry3d(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY())) * T_pantilt_laser;
}

void LaserGeometry::ValidateOrThrow() const {
  if (beams < 1) throw InputError("", 0, "laser.beams", "must be >= 1");
  if (!(fov_rad > 0.0) || fov_rad > 2.0 * std::numbers::pi) throw InputError("", 0, "laser.fov", "must be in (0, 360] deg");
  if (!(max_range_m > 0.0)) throw InputError("", 0, "laser.max_range_m", "must be > 0");
}

void InformationGainParams::ValidateOrThrow() const {
  if (beams_per_action < 1) throw InputError("", 0, "beams_per_action", "must be >= 1");
  if (max_source_clusters < 1) throw InputError("", 0, "max_source_clusters", "must be >= 1");
  if (max_clusters < max_source_clusters)
    throw InputError("", 0, "max_clusters", "must be >= max_source_clusters");
  if (particle_casts < 1) throw InputError("", 0, "particle_casts", "must be >= 1");
}

BeamSet ActionBeams(const LaserGeometry& laser, double tilt_rad, int beams) {
  BeamSet set;
  const Eigen::Isometry3d T = laser.T_base_laser(tilt_rad);
  set.T_base_laser.push_back(T);
  set.max_range_m = laser.max_range_m;
  const int n = std::max(1, std::min(beams, laser.beams));
  for (int b = 0; b < n; ++b) {
    const double angle = n == 1 ? 0.0 : -0.5 * laser.fov_rad + laser.fov_rad * b / (n - 1);
    const Eigen::Vector3d d_laser(std::cos(angle), std::sin(angle), 0.0);
    set.direction_laser.push_back(d_laser);
    set.origin_base_m.push_back(T.translation());
    set.direction_base.push_back(T.linear() * d_laser);
    set.range_m.push_back(std::numeric_limits<float>::quiet_NaN());
    set.no_return.push_back(0);
    set.label.push_back(BeamSet::kNoLabel);
    set.stamp_s.push_back(0.0);
    set.scan.push_back(0);
  }
  return set;
}

Particle ClusterCentrePose(const ParticleSet& particles, std::span<const double> weights,
                           const ParticleCluster& cluster, const Map& map) {
  const PoseMoments m = ComputePoseMoments(particles, weights, cluster.indices);
  Particle p{m.mean[0], m.mean[1], m.mean[2], m.mean[3], m.mean[4], m.mean[5], 0.0};
  const std::vector<double> ground = map.GroundHeights(p.x_m, p.y_m);
  if (!ground.empty()) {
    double best = ground.front();
    for (double g : ground)
      if (std::abs(g - m.mean[2]) < std::abs(best - m.mean[2])) best = g;
    p.z_m = best;
  }
  return p;
}

int ArgMaxGain(std::span<const ActionGain> actions) {
  int best = 0;
  for (int a = 1; a < static_cast<int>(actions.size()); ++a)
    if (actions[a].expected_gain_nats > actions[best].expected_gain_nats) best = a;
  return best;
}

InformationGainResult ExpectedInformationGains(const ParticleSet& particles, std::span<const double> weights,
                                               std::span<const ParticleCluster> clusters, const Map& map,
                                               const MeasurementModel& model, const LaserGeometry& laser,
                                               std::span<const double> tilts_rad,
                                               const InformationGainParams& params) {
  if (weights.size() != particles.size())
    throw std::invalid_argument("ExpectedInformationGains: one weight per particle expected");
  if (clusters.empty() || particles.empty())
    throw std::invalid_argument("ExpectedInformationGains: needs particles and their clusters");
  InformationGainResult result;
  const bool fast = params.mode == InformationGainParams::Mode::kFast;
  // Particle-side clusters (kFast) and source clusters: the heaviest ones.
  const std::size_t side = fast ? std::min<std::size_t>(clusters.size(), params.max_clusters) : clusters.size();
  const std::size_t sources = std::min<std::size_t>(side, params.max_source_clusters);
  result.source_clusters = static_cast<int>(sources);
  double covered = 0.0;
  for (std::size_t k = 0; k < side; ++k) covered += clusters[k].weight;
  for (std::size_t j = 0; j < sources; ++j) result.source_weight += clusters[j].weight;
  if (!(covered > 0.0)) throw std::invalid_argument("ExpectedInformationGains: the clusters carry no weight");
  result.covered_weight = fast ? covered : 1.0;

  // Source poses: the centres of the heaviest clusters.
  ParticleSet source_poses;
  source_poses.Resize(sources);
  for (std::size_t j = 0; j < sources; ++j) source_poses.Set(j, ClusterCentrePose(particles, weights, clusters[j], map));
  // Renormalised source weights w(I_j).
  std::vector<double> source_w(sources);
  for (std::size_t j = 0; j < sources; ++j) source_w[j] = clusters[j].weight / result.source_weight;

  // Prior entropy and, for kFast, the groups: their casting poses, W_g and S_g = sum w log w (weights
  // renormalised over the covered clusters).
  std::vector<double> W, S;
  ParticleSet group_poses;
  if (fast) {
    std::vector<Particle> poses;
    for (std::size_t k = 0; k < side; ++k) {
      const ParticleCluster& cl = clusters[k];
      const double wk = cl.weight / covered;
      const int groups = static_cast<int>(std::clamp<double>(std::round(params.particle_casts * wk), 1.0,
                                                             static_cast<double>(cl.indices.size())));
      if (groups == 1) {
        double s = 0.0;
        for (uint32_t i : cl.indices) s += XLogX(weights[i] / covered);
        poses.push_back(ClusterCentrePose(particles, weights, cl, map));
        W.push_back(wk);
        S.push_back(s);
        result.entropy_nats -= s;
        continue;
      }
      // Runs of the cluster's particles in the order of their heading about the cluster's mean heading (at the
      // ranges that matter, a few degrees of heading move a beam's end more than the cluster's width does), each
      // about wk / groups of weight (by count when weightless).
      std::vector<uint32_t> order(cl.indices.begin(), cl.indices.end());
      std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        return std::remainder(particles.yaw_rad[a] - cl.mean_yaw_rad, 2.0 * std::numbers::pi) <
               std::remainder(particles.yaw_rad[b] - cl.mean_yaw_rad, 2.0 * std::numbers::pi);
      });
      const bool weightless = !(cl.weight > 0.0);
      const double total = weightless ? static_cast<double>(cl.indices.size()) : cl.weight;
      double cum = 0.0;
      std::size_t at = 0;
      for (int g = 0; g < groups && at < order.size(); ++g) {
        const double end = total * (g + 1) / groups, mid = total * (g + 0.5) / groups;
        double wg = 0.0, s = 0.0;
        std::size_t rep = order[at];
        bool rep_set = false;
        while (at < order.size() && (cum < end || g == groups - 1)) {
          const uint32_t i = order[at++];
          const double wi = weightless ? 1.0 : weights[i];
          if (!rep_set && cum + wi >= mid) {
            rep = i;
            rep_set = true;
          }
          cum += wi;
          wg += weights[i] / covered;
          s += XLogX(weights[i] / covered);
        }
        poses.push_back(particles.Get(rep));
        W.push_back(wg);
        S.push_back(s);
        result.entropy_nats -= s;
      }
    }
    group_poses.Resize(poses.size());
    for (std::size_t g = 0; g < poses.size(); ++g) group_poses.Set(g, poses[g]);
  } else {
    for (double w : weights) result.entropy_nats -= XLogX(w);
  }
  std::vector<double> log_w;  // kExact: log w[i], -inf for 0
  if (!fast) {
    log_w.resize(weights.size());
    for (std::size_t i = 0; i < weights.size(); ++i)
      log_w[i] = weights[i] > 0.0 ? std::log(weights[i]) : -std::numeric_limits<double>::infinity();
  }

  result.casting_poses = static_cast<int>(fast ? group_poses.size() : particles.size());
  // Every action's beams in one set (action a is scan a), so the casts of a decision are two batched calls (one
  // parallel region each, which matters on a loaded machine) rather than two per action.
  BeamSet all;
  std::vector<std::size_t> first_beam = {0};
  for (std::size_t a = 0; a < tilts_rad.size(); ++a) {
    const BeamSet one = ActionBeams(laser, tilts_rad[a], params.beams_per_action);
    all.T_base_laser.push_back(one.T_base_laser[0]);
    all.max_range_m = one.max_range_m;
    for (std::size_t b = 0; b < one.size(); ++b) {
      all.origin_base_m.push_back(one.origin_base_m[b]);
      all.direction_base.push_back(one.direction_base[b]);
      all.direction_laser.push_back(one.direction_laser[b]);
      all.range_m.push_back(one.range_m[b]);
      all.no_return.push_back(0);
      all.label.push_back(BeamSet::kNoLabel);
      all.stamp_s.push_back(0.0);
      all.scan.push_back(static_cast<int32_t>(a));
    }
    first_beam.push_back(all.size());
  }
  const std::size_t k = all.size();
  auto t0 = Clock::now();
  // The hypothetical measurements z^a_j from the source centres, and the predictions they are scored against.
  std::vector<float> z_sources(sources * k, 0.0f);
  model.PredictRanges(all, source_poses, z_sources);
  const ParticleSet& targets = fast ? group_poses : particles;
  std::vector<float> predicted(targets.size() * k, 0.0f);
  model.PredictRanges(all, targets, predicted);
  result.rays += static_cast<long long>((sources + targets.size()) * k);
  result.casting_ms += MsSince(t0);

  t0 = Clock::now();
  const std::size_t poses = targets.size();
  std::vector<double> expected_entropy(tilts_rad.size(), 0.0);
  std::vector<double> scratch(predicted.size()), log_l(poses);
  for (std::size_t j = 0; j < sources; ++j) {
    const BeamSet measured = Measured(all, std::span<const float>(z_sources.data() + j * k, k));
    model.ScoreBeams(measured, predicted, scratch);
    for (std::size_t a = 0; a < tilts_rad.size(); ++a) {
      for (std::size_t p = 0; p < poses; ++p) {
        double sum_l = 0.0;
        for (std::size_t b = first_beam[a]; b < first_beam[a + 1]; ++b) sum_l += scratch[p * k + b];
        log_l[p] = sum_l;
      }
      double h = 0.0;
      if (fast) {
        // log p(z | a) = log sum_g W_g p(z | r_g); a_g = log p(z | r_g) - log p(z | a).
        double top = -std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < W.size(); ++c)
          if (W[c] > 0.0) top = std::max(top, log_l[c]);
        double sum = 0.0;
        for (std::size_t c = 0; c < W.size(); ++c)
          if (W[c] > 0.0) sum += W[c] * std::exp(log_l[c] - top);
        const double log_z = top + std::log(sum);
        for (std::size_t c = 0; c < W.size(); ++c) {
          if (!(W[c] > 0.0)) continue;
          const double e = log_l[c] - log_z;
          h -= std::exp(e) * (W[c] * e + S[c]);
        }
      } else {
        double top = -std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < poses; ++i) top = std::max(top, log_l[i] + log_w[i]);
        double sum = 0.0;
        for (std::size_t i = 0; i < poses; ++i) sum += std::exp(log_l[i] + log_w[i] - top);
        const double log_z = top + std::log(sum);
        // h = -sum pi log pi with log pi = l - log_z.
        for (std::size_t i = 0; i < poses; ++i) {
          const double l = log_l[i] + log_w[i] - log_z;
          if (std::isfinite(l)) h -= std::exp(l) * l;
        }
      }
      expected_entropy[a] += source_w[j] * h;
    }
  }
  result.scoring_ms += MsSince(t0);
  for (std::size_t a = 0; a < tilts_rad.size(); ++a)
    result.actions.push_back({tilts_rad[a], expected_entropy[a], result.entropy_nats - expected_entropy[a]});
  return result;
}

}  // namespace simloc
