// Expected information gain over clusters (active-MCL Eqs. 6-7), exact and cluster-shared.
#include "localizer/active/expected_information_gain.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "localizer/common/input_error.h"
#include "localizer/filter/parallel_loops.h"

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
  if (!(refine_mass >= 0.0 && refine_mass <= 1.0)) throw InputError("", 0, "refine_mass", "must be in [0, 1]");
  if (refine_max_particles < 0) throw InputError("", 0, "refine_max_particles", "must be >= 0");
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

namespace {

// The fast mode's groups: particles of one cluster that share one cast.
struct Group {
  std::vector<uint32_t> members;
  double W = 0.0;  // sum of the members' weights (renormalised over the covered clusters)
  double S = 0.0;  // sum of w log w over the members (same weights)
};

// Metres of beam-end motion per radian of heading in the grouping metric: at the ~5-10 m where most beams of a
// tilted fan end, a degree of heading moves the end 9-17 cm, as much as 9-17 cm of position.
constexpr double kYawScaleM = 8.0;

// A particle of a cluster being split: its index, weight and the three coordinates of the grouping metric.
struct SplitItem {
  uint32_t index;
  double w;
  std::array<double, 3> c;  // x, y, heading offset from the cluster's mean * kYawScaleM
};

// Splits `items` (particles of one cluster) into `groups` compact parts by recursive weighted-median splits
// along the widest of x, y and heading * kYawScaleM (weighted; by count where the part has no weight); appends
// each part's particle indices to `out`. groups <= items.size().
void SplitItems(std::vector<SplitItem> items, int groups, std::vector<std::vector<uint32_t>>& out) {
  if (groups <= 1 || items.size() <= 1) {
    std::vector<uint32_t>& part = out.emplace_back();
    part.reserve(items.size());
    for (const SplitItem& it : items) part.push_back(it.index);
    return;
  }
  double total = 0.0;
  for (const SplitItem& it : items) total += it.w;
  const bool weightless = !(total > 0.0);  // split by count
  auto wt = [&](const SplitItem& it) { return weightless ? 1.0 : it.w; };
  if (weightless) total = static_cast<double>(items.size());
  int axis = 0;
  double widest = -1.0;
  for (int a = 0; a < 3; ++a) {
    double m = 0.0, m2 = 0.0;
    for (const SplitItem& it : items) {
      const double c = it.c[a];
      m += wt(it) * c;
      m2 += wt(it) * c * c;
    }
    m /= total;
    const double var = m2 / total - m * m;
    if (var > widest) widest = var, axis = a;
  }
  std::stable_sort(items.begin(), items.end(),
                   [axis](const SplitItem& a, const SplitItem& b) { return a.c[axis] < b.c[axis]; });
  const int g1 = groups / 2, g2 = groups - g1;
  const double target = total * g1 / groups;
  std::size_t split = 0;
  double cum = 0.0;
  while (split < items.size() && cum + 0.5 * wt(items[split]) < target) cum += wt(items[split++]);
  split = std::clamp<std::size_t>(split, static_cast<std::size_t>(g1), items.size() - static_cast<std::size_t>(g2));
  std::vector<SplitItem> right(items.begin() + static_cast<std::ptrdiff_t>(split), items.end());
  items.resize(split);
  SplitItems(std::move(items), g1, out);
  SplitItems(std::move(right), g2, out);
}

// Splits `idx` (particles of one cluster, mean heading `mean_yaw`) into `groups` compact parts (SplitItems).
// groups <= idx.size().
void SplitIntoGroups(const ParticleSet& p, std::span<const double> w, std::span<const uint32_t> idx, int groups,
                     double mean_yaw, std::vector<std::vector<uint32_t>>& out) {
  std::vector<SplitItem> items;
  items.reserve(idx.size());
  for (uint32_t i : idx)
    items.push_back({i, w[i],
                     {p.x_m[i], p.y_m[i], kYawScaleM * std::remainder(p.yaw_rad[i] - mean_yaw, 2.0 * std::numbers::pi)}});
  SplitItems(std::move(items), groups, out);
}

// Every action's beams in one set (action a is scan a), so the casts of a decision are a few batched calls (one
// parallel region each, which matters on a loaded machine) rather than a few per action. first_beam[a] .. [a+1].
BeamSet AllActionBeams(const LaserGeometry& laser, std::span<const double> tilts_rad, int beams,
                       std::vector<std::size_t>& first_beam) {
  BeamSet all;
  first_beam = {0};
  for (std::size_t a = 0; a < tilts_rad.size(); ++a) {
    const BeamSet one = ActionBeams(laser, tilts_rad[a], beams);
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
  return all;
}

// log p(z^a_j | pose p) for every source j, action a and pose p: out[(j * actions + a) * poses + p]. measured[j]:
// the action beams with source j's ranges. The work is split into (source, block of poses) items taken by the
// threads as they come (a dynamic schedule: the sources' costs differ, and a few long items on two threads left
// one idle); every item writes only its own block of `out`, so the numbers are the same for every thread count.
std::vector<double> SourceLogLikelihoods(const MeasurementModel& model, std::span<const BeamSet> measured,
                                         std::span<const std::size_t> first_beam, std::span<const float> predicted,
                                         std::size_t poses, bool fused) {
  const std::size_t sources = measured.size(), actions = first_beam.size() - 1, k = first_beam.back();
  std::vector<double> out(sources * actions * poses, 0.0);
  if (sources == 0 || poses == 0) return out;
  // About 8 items per thread, none under kMinBlockPoses poses (each model call prepares its beams once).
  constexpr std::size_t kMinBlockPoses = 32;
  const int threads = LoopThreads(sources * poses, 0, 2);  // OpenMP's default (1 when it offers one)
  const std::size_t want = (8 * static_cast<std::size_t>(threads) + sources - 1) / sources;
  const std::size_t blocks = std::clamp<std::size_t>(want, 1, std::max<std::size_t>(1, poses / kMinBlockPoses));
  const std::size_t block = (poses + blocks - 1) / blocks;
  const auto items = static_cast<std::ptrdiff_t>(sources * blocks);
#pragma omp parallel num_threads(items > 1 ? threads : 1)
  {
    std::vector<double> sums;  // sums[(p - p0) * actions + a]
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t item = 0; item < items; ++item) {
      const std::size_t j = static_cast<std::size_t>(item) / blocks, b = static_cast<std::size_t>(item) % blocks;
      const std::size_t p0 = b * block, p1 = std::min(poses, p0 + block);
      if (p0 >= p1) continue;
      sums.resize((p1 - p0) * actions);
      const auto block_predicted = predicted.subspan(p0 * k, (p1 - p0) * k);
      if (fused)
        model.ScoreBeamGroups(measured[j], block_predicted, first_beam, sums);
      else
        model.MeasurementModel::ScoreBeamGroups(measured[j], block_predicted, first_beam, sums);
      for (std::size_t a = 0; a < actions; ++a)
        for (std::size_t p = p0; p < p1; ++p) out[(j * actions + a) * poses + p] = sums[(p - p0) * actions + a];
    }
  }
  return out;
}

// The distinct poses of a set (equal when all six coordinates have the same bits) and, per pose, its row among
// them. A resampled filter cloud is mostly copies (a tracking update keeps a few dozen parents of 1,000), and a
// copy casts the same rays and scores the same numbers, so each distinct pose is cast and scored once.
struct DistinctPoses {
  ParticleSet set;
  std::vector<uint32_t> row;  // row[i]: pose i is set's row row[i]
};

DistinctPoses Distinct(const ParticleSet& poses) {
  using Key = std::array<uint64_t, 6>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (uint64_t v : k) h = (h ^ v) * 0x100000001b3ULL, h ^= h >> 29;
      return static_cast<std::size_t>(h);
    }
  };
  auto bits = [](double v) {
    uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  DistinctPoses d;
  d.row.resize(poses.size());
  std::unordered_map<Key, uint32_t, KeyHash> seen;
  seen.reserve(poses.size());
  std::vector<uint32_t> first;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Key key{bits(poses.x_m[i]), bits(poses.y_m[i]), bits(poses.z_m[i]),
                  bits(poses.roll_rad[i]), bits(poses.pitch_rad[i]), bits(poses.yaw_rad[i])};
    const auto [it, added] = seen.emplace(key, static_cast<uint32_t>(first.size()));
    if (added) first.push_back(static_cast<uint32_t>(i));
    d.row[i] = it->second;
  }
  d.set.Resize(first.size());
  for (std::size_t r = 0; r < first.size(); ++r) d.set.Set(r, poses.Get(first[r]));
  return d;
}

// log p(z^a_j | pose p) for every source j, action a and pose p of `poses` (layout of SourceLogLikelihoods),
// casting and scoring each distinct pose once: the same numbers, to the bit, as casting every pose.
std::vector<double> PoseLogLikelihoods(const MeasurementModel& model, const BeamSet& all,
                                       std::span<const std::size_t> first_beam, std::span<const BeamSet> measured,
                                       const ParticleSet& poses, const InformationGainParams& params,
                                       InformationGainResult& result) {
  const std::size_t k = all.size(), actions = first_beam.size() - 1, P = poses.size(), sources = measured.size();
  auto t0 = Clock::now();
  DistinctPoses d;
  if (params.cast_distinct_poses_once) {
    d = Distinct(poses);
  } else {
    d.set = poses;
    d.row.resize(P);
    for (std::size_t p = 0; p < P; ++p) d.row[p] = static_cast<uint32_t>(p);
  }
  const std::size_t U = d.set.size();
  std::vector<float> predicted(U * k, 0.0f);
  model.PredictRanges(all, d.set, predicted);
  result.rays += static_cast<long long>(U * k);
  result.distinct_casting_poses += static_cast<int>(U);
  result.casting_ms += MsSince(t0);
  t0 = Clock::now();
  const std::vector<double> log_u = SourceLogLikelihoods(model, measured, first_beam, predicted, U, params.fused_action_scoring);
  std::vector<double> out;
  if (U == P) {
    out = log_u;
  } else {
    out.resize(sources * actions * P);
    for (std::size_t ja = 0; ja < sources * actions; ++ja)
      for (std::size_t p = 0; p < P; ++p) out[ja * P + p] = log_u[ja * U + d.row[p]];
  }
  result.scoring_ms += MsSince(t0);
  return out;
}

// expected_entropy[a] += w(I_j) * row_entropy[j * actions + a], source by source in order (the serial sum's
// rounding, whatever thread computed each row).
void AddRowEntropies(std::span<const double> row_entropy, std::span<const double> source_w,
                     std::vector<double>& expected_entropy) {
  const std::size_t actions = expected_entropy.size();
  for (std::size_t j = 0; j < source_w.size(); ++j)
    for (std::size_t a = 0; a < actions; ++a) expected_entropy[a] += source_w[j] * row_entropy[j * actions + a];
}

ParticleSet ToSet(const std::vector<Particle>& poses) {
  ParticleSet s;
  s.Resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) s.Set(i, poses[i]);
  return s;
}

}  // namespace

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

  // Source poses (the centres of the heaviest clusters) and their renormalised weights w(I_j).
  std::vector<Particle> source_list;
  for (std::size_t j = 0; j < sources; ++j) source_list.push_back(ClusterCentrePose(particles, weights, clusters[j], map));
  const ParticleSet source_poses = ToSet(source_list);
  std::vector<double> source_w(sources);
  for (std::size_t j = 0; j < sources; ++j) source_w[j] = clusters[j].weight / result.source_weight;

  std::vector<std::size_t> first_beam;
  const BeamSet all = AllActionBeams(laser, tilts_rad, params.beams_per_action, first_beam);
  const std::size_t k = all.size(), actions = tilts_rad.size();
  const double kInf = std::numeric_limits<double>::infinity();

  auto t0 = Clock::now();
  // The hypothetical measurements z^a_j from the source centres.
  std::vector<float> z_sources(sources * k, 0.0f);
  model.PredictRanges(all, source_poses, z_sources);
  result.rays += static_cast<long long>(sources * k);
  result.casting_ms += MsSince(t0);
  std::vector<BeamSet> measured;
  for (std::size_t j = 0; j < sources; ++j) measured.push_back(Measured(all, std::span<const float>(z_sources).subspan(j * k, k)));
  std::vector<double> expected_entropy(actions, 0.0);

  if (!fast) {
    for (double w : weights) result.entropy_nats -= XLogX(w);
    std::vector<double> log_w(weights.size());
    for (std::size_t i = 0; i < weights.size(); ++i) log_w[i] = weights[i] > 0.0 ? std::log(weights[i]) : -kInf;
    const std::size_t poses = particles.size();
    result.casting_poses = static_cast<int>(poses);
    const std::vector<double> log_l = PoseLogLikelihoods(model, all, first_beam, measured, particles, params,
                                                         result);
    t0 = Clock::now();
    // One (source, action) row per iteration, each writing its own entropy; summed below in the serial order.
    std::vector<double> row_entropy(sources * actions, 0.0);
    ParallelFor(
        sources * actions, 0,
        [&](std::size_t row) {
          const double* l = log_l.data() + row * poses;
          double top = -kInf;
          for (std::size_t i = 0; i < poses; ++i) top = std::max(top, l[i] + log_w[i]);
          double sum = 0.0;
          for (std::size_t i = 0; i < poses; ++i) sum += std::exp(l[i] + log_w[i] - top);
          const double log_z = top + std::log(sum);
          double h = 0.0;  // -sum pi log pi, log pi = l + log w - log_z
          for (std::size_t i = 0; i < poses; ++i) {
            const double lp = l[i] + log_w[i] - log_z;
            if (std::isfinite(lp)) h -= std::exp(lp) * lp;
          }
          row_entropy[row] = h;
        },
        2);
    AddRowEntropies(row_entropy, source_w, expected_entropy);
    result.scoring_ms += MsSince(t0);
  } else {
    // Groups: each covered cluster gets about particle_casts * w(I_k) of them (at least one), compact in position
    // and heading; a group's cast is from its weighted mean pose (z on the map surface).
    std::vector<Group> groups;
    std::vector<Particle> group_pose_list;
    for (std::size_t c = 0; c < side; ++c) {
      const ParticleCluster& cl = clusters[c];
      const double wk = cl.weight / covered;
      const int n = static_cast<int>(std::clamp<double>(std::round(params.particle_casts * wk), 1.0,
                                                        static_cast<double>(cl.indices.size())));
      std::vector<std::vector<uint32_t>> parts;
      SplitIntoGroups(particles, weights, cl.indices, n, cl.mean_yaw_rad, parts);
      for (auto& members : parts) {
        Group g;
        for (uint32_t i : members) {
          g.W += weights[i] / covered;
          g.S += XLogX(weights[i] / covered);
        }
        result.entropy_nats -= g.S;
        if (members.size() == 1) {
          group_pose_list.push_back(particles.Get(members.front()));  // a group of one is cast exactly
        } else {
          ParticleCluster as_cluster;
          as_cluster.indices = members;
          group_pose_list.push_back(ClusterCentrePose(particles, weights, as_cluster, map));
        }
        g.members = std::move(members);
        groups.push_back(std::move(g));
      }
    }
    const std::size_t G = groups.size();
    const std::vector<double> log_lg =
        PoseLogLikelihoods(model, all, first_beam, measured, ToSet(group_pose_list), params, result);
    t0 = Clock::now();
    // log W_g once per group (the sums below take it sources x actions times).
    std::vector<double> log_W(G, -kInf);
    for (std::size_t g = 0; g < G; ++g)
      if (groups[g].W > 0.0) log_W[g] = std::log(groups[g].W);
    // Pass 1: the posterior mass each group takes, weighted by its source, for every (source, action). A group
    // whose mass reaches refine_mass somewhere is where sharing one likelihood among its members would flatten
    // a sharp posterior most (the entropy error of a group is at most its mass times log of its size).
    std::vector<double> importance(G, 0.0);
    {
      // One (source, action) row per iteration, each writing its own masses; the max over the rows is exact, so
      // the importances are the serial loop's whatever the split.
      std::vector<double> mass(sources * actions * G, 0.0);
      ParallelFor(
          sources * actions, 0,
          [&](std::size_t row) {
            const double* l = log_lg.data() + row * G;
            double top = -kInf;
            for (std::size_t g = 0; g < G; ++g)
              if (groups[g].W > 0.0) top = std::max(top, l[g] + log_W[g]);
            double sum = 0.0;
            for (std::size_t g = 0; g < G; ++g)
              if (groups[g].W > 0.0) sum += std::exp(l[g] + log_W[g] - top);
            const double log_z = top + std::log(sum);
            const double sw = source_w[row / actions];
            for (std::size_t g = 0; g < G; ++g)
              if (groups[g].W > 0.0 && groups[g].members.size() > 1)
                mass[row * G + g] = sw * std::exp(l[g] + log_W[g] - log_z);
          },
          2);
      for (std::size_t row = 0; row < sources * actions; ++row)
        for (std::size_t g = 0; g < G; ++g) importance[g] = std::max(importance[g], mass[row * G + g]);
    }
    result.scoring_ms += MsSince(t0);
    // Refinement: the most important groups (down to refine_mass, up to refine_max_particles particles in all)
    // are cast from every member, so that their posterior is exact.
    std::vector<uint32_t> by_importance(G);
    for (std::size_t g = 0; g < G; ++g) by_importance[g] = static_cast<uint32_t>(g);
    std::stable_sort(by_importance.begin(), by_importance.end(),
                     [&](uint32_t a, uint32_t b) { return importance[a] > importance[b]; });
    std::vector<uint8_t> refined(G, 0);
    std::vector<uint32_t> refined_particles;
    for (uint32_t g : by_importance) {
      if (!(importance[g] >= params.refine_mass) || importance[g] <= 0.0) break;
      if (refined_particles.size() + groups[g].members.size() > static_cast<std::size_t>(params.refine_max_particles))
        continue;
      refined[g] = 1;
      refined_particles.insert(refined_particles.end(), groups[g].members.begin(), groups[g].members.end());
    }
    const std::size_t R = refined_particles.size();
    std::vector<double> log_lr;
    if (R > 0) {
      std::vector<Particle> list;
      for (uint32_t i : refined_particles) list.push_back(particles.Get(i));
      log_lr = PoseLogLikelihoods(model, all, first_beam, measured, ToSet(list), params, result);
    }
    result.refined_particles = static_cast<int>(R);
    result.casting_poses = static_cast<int>(G + R);
    t0 = Clock::now();
    std::vector<double> log_wr(R);
    for (std::size_t r = 0; r < R; ++r) {
      const double w = weights[refined_particles[r]] / covered;
      log_wr[r] = w > 0.0 ? std::log(w) : -kInf;
    }
    std::vector<double> row_entropy(sources * actions, 0.0);
    ParallelFor(
        sources * actions, 0,
        [&](std::size_t row) {
          const double* l = log_lg.data() + row * G;
          const double* lr = R > 0 ? log_lr.data() + row * R : nullptr;
          // log p(z | a) = log (sum over unrefined groups W_g p(z | r_g) + sum over refined particles w_i p(z | x_i)).
          double top = -kInf;
          for (std::size_t g = 0; g < G; ++g)
            if (!refined[g] && groups[g].W > 0.0) top = std::max(top, l[g] + log_W[g]);
          for (std::size_t r = 0; r < R; ++r) top = std::max(top, lr[r] + log_wr[r]);
          double sum = 0.0;
          for (std::size_t g = 0; g < G; ++g)
            if (!refined[g] && groups[g].W > 0.0) sum += std::exp(l[g] + log_W[g] - top);
          for (std::size_t r = 0; r < R; ++r) sum += std::exp(lr[r] + log_wr[r] - top);
          const double log_z = top + std::log(sum);
          double h = 0.0;
          // An unrefined group: sum_{i in g} pi_i log pi_i = e^(a_g) (W_g a_g + S_g), a_g = log p(z | r_g) - log_z.
          for (std::size_t g = 0; g < G; ++g) {
            if (refined[g] || !(groups[g].W > 0.0)) continue;
            const double e = l[g] - log_z;
            h -= std::exp(e) * (groups[g].W * e + groups[g].S);
          }
          for (std::size_t r = 0; r < R; ++r) {
            const double lp = lr[r] + log_wr[r] - log_z;
            if (std::isfinite(lp)) h -= std::exp(lp) * lp;
          }
          row_entropy[row] = h;
        },
        2);
    AddRowEntropies(row_entropy, source_w, expected_entropy);
    result.scoring_ms += MsSince(t0);
  }
  for (std::size_t a = 0; a < actions; ++a)
    result.actions.push_back({tilts_rad[a], expected_entropy[a], result.entropy_nats - expected_entropy[a]});
  return result;
}

ParticleSet WithSharedAttitude(const ParticleSet& particles, std::span<const double> weights) {
  if (weights.size() != particles.size())
    throw std::invalid_argument("WithSharedAttitude: one weight per particle needed");
  std::vector<uint32_t> all(particles.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint32_t>(i);
  const PoseMoments m = ComputePoseMoments(particles, weights, all);
  ParticleSet out = particles;
  std::fill(out.roll_rad.begin(), out.roll_rad.end(), m.mean[3]);
  std::fill(out.pitch_rad.begin(), out.pitch_rad.end(), m.mean[4]);
  return out;
}

}  // namespace simloc
