// Ball-candidate QT clustering with a guaranteed diameter, and cluster moments.
#include "localizer/filter/clustering.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/filter/key_index.h"
#include "localizer/filter/parallel_loops.h"

namespace simloc {
namespace {

using CellKey = uint64_t;

// 21 bits per axis, offset so negative indices stay positive.
CellKey KeyOf(int64_t ix, int64_t iy, int64_t iz) {
  constexpr int64_t kOffset = 1 << 20;
  return (static_cast<uint64_t>(ix + kOffset) & 0x1FFFFF) << 42 | (static_cast<uint64_t>(iy + kOffset) & 0x1FFFFF) << 21 |
         (static_cast<uint64_t>(iz + kOffset) & 0x1FFFFF);
}

struct Cell {
  int64_t ix = 0, iy = 0, iz = 0;
  std::vector<uint32_t> members;  // ascending particle indices
  uint32_t free = 0;              // members not yet clustered
};

// Weight and count of the free particles of a ball, compared weight first, then count.
struct BallScore {
  double weight = 0.0;
  uint32_t count = 0;
  bool operator<(const BallScore& o) const { return weight != o.weight ? weight < o.weight : count < o.count; }
  bool operator==(const BallScore& o) const { return weight == o.weight && count == o.count; }
};

class BallIndex {
 public:
  // Stops (overflow() true) as soon as more than max_cells cells are occupied: the set is then partitioned by
  // the grid instead, and the rest of the index would be built for nothing.
  BallIndex(const ParticleSet& particles, std::span<const double> weights, const ClusteringParams& params)
      : p_(particles), w_(weights), cell_m_(params.cell_m), radius_m_(0.5 * params.max_diameter_m) {
    const auto max_cells = static_cast<std::size_t>(params.max_qt_cells);
    index_of_.reserve(std::min(particles.size(), max_cells + 1));
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const int64_t ix = Bin(particles.x_m[i]), iy = Bin(particles.y_m[i]), iz = Bin(particles.z_m[i]);
      auto [it, inserted] = index_of_.try_emplace(KeyOf(ix, iy, iz), static_cast<uint32_t>(cells_.size()));
      if (inserted) {
        if (cells_.size() == max_cells) {
          overflow_ = true;
          return;
        }
        cells_.push_back(Cell{ix, iy, iz, {}, 0});
      }
      Cell& cell = cells_[it->second];
      cell.members.push_back(static_cast<uint32_t>(i));
      ++cell.free;
    }
    taken_.assign(particles.size(), 0);
  }
  bool overflow() const { return overflow_; }
  std::vector<Cell>& cells() { return cells_; }
  Eigen::Vector3d CentreOf(const Cell& c) const {
    return {(c.ix + 0.5) * cell_m_, (c.iy + 0.5) * cell_m_, (c.iz + 0.5) * cell_m_};
  }
  // Calls visit(i) for every free particle within the radius of `centre`, cells and members in a fixed order.
  template <typename F>
  void ForFreeInBall(const Eigen::Vector3d& centre, F&& visit) const {
    const double r2 = radius_m_ * radius_m_;
    const int64_t x0 = Bin(centre.x() - radius_m_), x1 = Bin(centre.x() + radius_m_);
    const int64_t y0 = Bin(centre.y() - radius_m_), y1 = Bin(centre.y() + radius_m_);
    const int64_t z0 = Bin(centre.z() - radius_m_), z1 = Bin(centre.z() + radius_m_);
    for (int64_t ix = x0; ix <= x1; ++ix)
      for (int64_t iy = y0; iy <= y1; ++iy)
        for (int64_t iz = z0; iz <= z1; ++iz) {
          auto it = index_of_.find(KeyOf(ix, iy, iz));
          if (it == index_of_.end() || cells_[it->second].free == 0) continue;
          for (uint32_t i : cells_[it->second].members) {
            if (taken_[i]) continue;
            const double dx = p_.x_m[i] - centre.x(), dy = p_.y_m[i] - centre.y(), dz = p_.z_m[i] - centre.z();
            if (dx * dx + dy * dy + dz * dz <= r2) visit(i);
          }
        }
  }
  BallScore Score(const Eigen::Vector3d& centre) const {
    BallScore s;
    ForFreeInBall(centre, [&](uint32_t i) {
      s.weight += w_[i];
      ++s.count;
    });
    return s;
  }
  Eigen::Vector3d FreeMean(const Eigen::Vector3d& centre) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double w_sum = 0.0;
    uint32_t n = 0;
    Eigen::Vector3d plain = Eigen::Vector3d::Zero();
    ForFreeInBall(centre, [&](uint32_t i) {
      const Eigen::Vector3d x(p_.x_m[i], p_.y_m[i], p_.z_m[i]);
      sum += w_[i] * x;
      w_sum += w_[i];
      plain += x;
      ++n;
    });
    if (w_sum > 0.0) return sum / w_sum;
    return n > 0 ? Eigen::Vector3d(plain / n) : centre;
  }
  std::vector<uint32_t> Take(const Eigen::Vector3d& centre) {
    std::vector<uint32_t> out;
    ForFreeInBall(centre, [&](uint32_t i) { out.push_back(i); });
    for (uint32_t i : out) {
      taken_[i] = 1;
      --cells_[index_of_.at(KeyOf(Bin(p_.x_m[i]), Bin(p_.y_m[i]), Bin(p_.z_m[i])))].free;
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  CellKey Key(const Cell& c) const { return KeyOf(c.ix, c.iy, c.iz); }
  bool Taken(uint32_t i) const { return taken_[i] != 0; }

 private:
  int64_t Bin(double v) const { return static_cast<int64_t>(std::floor(v / cell_m_)); }
  const ParticleSet& p_;
  std::span<const double> w_;
  double cell_m_, radius_m_;
  std::vector<Cell> cells_;
  std::unordered_map<CellKey, uint32_t> index_of_;
  std::vector<uint8_t> taken_;
  bool overflow_ = false;
};

}  // namespace

void ClusteringParams::ValidateOrThrow() const {
  if (!(max_diameter_m > 0.0) || !std::isfinite(max_diameter_m))
    throw InputError("", 0, "max_diameter_m", "must be a finite number > 0");
  if (!(cell_m > 0.0) || cell_m > max_diameter_m / std::sqrt(3.0) * (1.0 + 1e-12))
    throw InputError("", 0, "cell_m", "must be in (0, max_diameter_m / sqrt(3)]");
  if (max_qt_cells < 1) throw InputError("", 0, "max_qt_cells", "must be >= 1");
}

namespace {

// Weight, weighted centroid and circular mean heading of a cluster's particles (plain means when weightless).
void FinishCluster(const ParticleSet& particles, std::span<const double> weights, ParticleCluster& cluster) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double w_sum = 0.0, ys = 0.0, yc = 0.0;
  for (uint32_t i : cluster.indices) {
    sum += weights[i] * Eigen::Vector3d(particles.x_m[i], particles.y_m[i], particles.z_m[i]);
    w_sum += weights[i];
    ys += weights[i] * std::sin(particles.yaw_rad[i]);
    yc += weights[i] * std::cos(particles.yaw_rad[i]);
  }
  cluster.weight = w_sum;
  if (w_sum > 0.0) {
    cluster.centroid_m = sum / w_sum;
  } else {
    ys = yc = 0.0;
    cluster.centroid_m.setZero();
    for (uint32_t i : cluster.indices) {
      cluster.centroid_m += Eigen::Vector3d(particles.x_m[i], particles.y_m[i], particles.z_m[i]);
      ys += std::sin(particles.yaw_rad[i]);
      yc += std::cos(particles.yaw_rad[i]);
    }
    cluster.centroid_m /= static_cast<double>(cluster.indices.size());
  }
  cluster.mean_yaw_rad = std::atan2(ys, yc);
}

// The grid partition of a sparse set: every occupied cube of side max_diameter_m / sqrt(3) (its diagonal is the
// diameter) is one cluster, numbered in the order of first occupation. cell[i]: particle i's cluster; offsets
// and members: the clusters' particles, ascending, as one CSR array.
struct GridPartition {
  std::vector<uint32_t> cell;
  std::vector<uint32_t> offsets;
  std::vector<uint32_t> members;
  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

GridPartition PartitionByGrid(const ParticleSet& particles, const ClusteringParams& params) {
  const double side_m = params.max_diameter_m / std::sqrt(3.0) * (1.0 - 1e-9);
  auto bin = [&](double v) { return static_cast<int64_t>(std::floor(v / side_m)); };
  const std::size_t n = particles.size();
  std::vector<CellKey> key(n);
  ParallelFor(n, 0, [&](std::size_t i) { key[i] = KeyOf(bin(particles.x_m[i]), bin(particles.y_m[i]), bin(particles.z_m[i])); });
  GridPartition g;
  g.cell.resize(n);
  KeyIndex ids(n / 2 + 1);
  for (std::size_t i = 0; i < n; ++i) g.cell[i] = ids.Insert(key[i]);
  g.offsets.assign(ids.size() + 1, 0);
  for (uint32_t c : g.cell) ++g.offsets[c + 1];
  for (std::size_t c = 0; c < ids.size(); ++c) g.offsets[c + 1] += g.offsets[c];
  std::vector<uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  g.members.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.members[fill[g.cell[i]]++] = static_cast<uint32_t>(i);
  return g;
}

std::vector<ParticleCluster> GridClusters(const ParticleSet& particles, std::span<const double> weights,
                                          const ClusteringParams& params) {
  const GridPartition g = PartitionByGrid(particles, params);
  const std::size_t m = g.size();
  std::vector<ParticleCluster> clusters(m);
  ParallelFor(m, 0, [&](std::size_t c) {
    clusters[c].indices.assign(g.members.begin() + g.offsets[c], g.members.begin() + g.offsets[c + 1]);
    FinishCluster(particles, weights, clusters[c]);
  });
  // By descending weight, ties in the order of first occupation (a stable sort of the cluster numbers).
  std::vector<uint32_t> order(m);
  for (std::size_t c = 0; c < m; ++c) order[c] = static_cast<uint32_t>(c);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return clusters[a].weight > clusters[b].weight; });
  std::vector<ParticleCluster> sorted(m);
  ParallelFor(m, 0, [&](std::size_t k) { sorted[k] = std::move(clusters[order[k]]); });
  return sorted;
}

// The heaviest grid cluster's particles (the first of GridClusters' order), without making the others.
std::vector<uint32_t> HeaviestGridCluster(const ParticleSet& particles, std::span<const double> weights,
                                          const ClusteringParams& params) {
  const GridPartition g = PartitionByGrid(particles, params);
  // Each cluster's weight summed over its particles in ascending order, as FinishCluster sums it.
  std::vector<double> w(g.size(), 0.0);
  for (std::size_t i = 0; i < particles.size(); ++i) w[g.cell[i]] += weights[i];
  std::size_t best = 0;
  for (std::size_t c = 1; c < w.size(); ++c)
    if (w[c] > w[best]) best = c;
  return std::vector<uint32_t>(g.members.begin() + g.offsets[best], g.members.begin() + g.offsets[best + 1]);
}

}  // namespace

namespace {

// ClusterParticles; heaviest_only: a sparse set (the grid partition) gives only its heaviest cluster (its
// indices and moments), which is all the estimate needs, without making the others.
std::vector<ParticleCluster> Cluster(const ParticleSet& particles, std::span<const double> weights,
                                     const ClusteringParams& params, bool heaviest_only) {
  if (weights.size() != particles.size())
    throw std::invalid_argument("ClusterParticles: one weight per particle expected");
  BallIndex index(particles, weights, params);
  if (index.overflow() && heaviest_only) {
    std::vector<ParticleCluster> one(1);
    one[0].indices = HeaviestGridCluster(particles, weights, params);
    FinishCluster(particles, weights, one[0]);
    return one;
  }
  if (index.overflow()) return GridClusters(particles, weights, params);
  std::vector<Cell>& cells = index.cells();
  // Max-heap of (score, -key) per cell; a popped entry is re-scored and accepted only when still the best.
  struct Entry {
    BallScore score;
    CellKey key;
    uint32_t cell;
  };
  auto less = [](const Entry& a, const Entry& b) {
    if (!(a.score == b.score)) return a.score < b.score;
    return a.key > b.key;
  };
  std::vector<Entry> initial;
  initial.reserve(cells.size());
  for (uint32_t c = 0; c < cells.size(); ++c)
    initial.push_back({index.Score(index.CentreOf(cells[c])), index.Key(cells[c]), c});
  std::priority_queue<Entry, std::vector<Entry>, decltype(less)> heap(less, std::move(initial));
  std::vector<ParticleCluster> clusters;
  while (!heap.empty()) {
    Entry top = heap.top();
    heap.pop();
    const Eigen::Vector3d cell_centre = index.CentreOf(cells[top.cell]);
    const BallScore now = index.Score(cell_centre);
    if (now.count == 0) continue;
    if (!(now == top.score)) {
      if (!heap.empty() && less(Entry{now, top.key, top.cell}, heap.top())) {
        heap.push({now, top.key, top.cell});
        continue;
      }
    }
    // The best candidate: re-centre it on the mean of its free particles while that gathers more.
    Eigen::Vector3d centre = cell_centre;
    BallScore best = now;
    for (int step = 0; step < 2; ++step) {
      const Eigen::Vector3d shifted = index.FreeMean(centre);
      const BallScore s = index.Score(shifted);
      if (!(best < s)) break;
      best = s;
      centre = shifted;
    }
    ParticleCluster cluster;
    cluster.indices = index.Take(centre);
    FinishCluster(particles, weights, cluster);
    clusters.push_back(std::move(cluster));
    // The cell's own ball may still hold free particles (the shifted ball missed them): score it again later.
    if (cells[top.cell].free > 0) heap.push({index.Score(cell_centre), top.key, top.cell});
  }
  // Rounding at a cell corner could leave a particle outside its own cell's ball: it becomes a cluster of one.
  for (uint32_t i = 0; i < particles.size(); ++i) {
    if (index.Taken(i)) continue;
    ParticleCluster single;
    single.indices = {i};
    single.weight = weights[i];
    single.centroid_m = Eigen::Vector3d(particles.x_m[i], particles.y_m[i], particles.z_m[i]);
    single.mean_yaw_rad = particles.yaw_rad[i];
    clusters.push_back(std::move(single));
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const ParticleCluster& a, const ParticleCluster& b) { return a.weight > b.weight; });
  return clusters;
}

}  // namespace

std::vector<ParticleCluster> ClusterParticles(const ParticleSet& particles, std::span<const double> weights,
                                              const ClusteringParams& params) {
  return Cluster(particles, weights, params, false);
}

PoseMoments ComputePoseMoments(const ParticleSet& particles, std::span<const double> weights,
                               std::span<const uint32_t> indices) {
  PoseMoments m;
  if (indices.empty()) return m;
  double w_sum = 0.0;
  for (uint32_t i : indices) w_sum += weights[i];
  const bool uniform = !(w_sum > 0.0);
  auto weight_of = [&](uint32_t i) { return uniform ? 1.0 / indices.size() : weights[i] / w_sum; };
  const std::vector<double>* angles[3] = {&particles.roll_rad, &particles.pitch_rad, &particles.yaw_rad};
  double s[3] = {0, 0, 0}, c[3] = {0, 0, 0};
  for (uint32_t i : indices) {
    const double w = weight_of(i);
    m.mean[0] += w * particles.x_m[i];
    m.mean[1] += w * particles.y_m[i];
    m.mean[2] += w * particles.z_m[i];
    for (int a = 0; a < 3; ++a) {
      s[a] += w * std::sin((*angles[a])[i]);
      c[a] += w * std::cos((*angles[a])[i]);
    }
  }
  for (int a = 0; a < 3; ++a) m.mean[3 + a] = std::atan2(s[a], c[a]);
  m.covariance.setZero();
  for (uint32_t i : indices) {
    const double w = weight_of(i);
    Eigen::Matrix<double, 6, 1> d;
    d << particles.x_m[i] - m.mean[0], particles.y_m[i] - m.mean[1], particles.z_m[i] - m.mean[2],
        WrapAngle(particles.roll_rad[i] - m.mean[3]), WrapAngle(particles.pitch_rad[i] - m.mean[4]),
        WrapAngle(particles.yaw_rad[i] - m.mean[5]);
    m.covariance += w * d * d.transpose();
  }
  m.weight = uniform ? 0.0 : w_sum;
  return m;
}

double PlanarSpread(const ParticleSet& particles, std::span<const double> weights) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) mx += weights[i] * particles.x_m[i], my += weights[i] * particles.y_m[i];
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Eigen::Vector2d d(particles.x_m[i] - mx, particles.y_m[i] - my);
    cov += weights[i] * d * d.transpose();
  }
  return std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues()(1)));
}

PoseEstimate EstimateFromBestCluster(const ParticleSet& particles, std::span<const double> weights,
                                     const ClusteringParams& params, double stamp_s) {
  PoseEstimate estimate;
  estimate.stamp_s = stamp_s;
  if (particles.empty()) return estimate;
  const auto clusters = Cluster(particles, weights, params, true);
  const PoseMoments m = ComputePoseMoments(particles, weights, clusters.front().indices);
  estimate.valid = true;
  estimate.T_world_base = MakePose(m.mean[0], m.mean[1], m.mean[2], m.mean[3], m.mean[4], m.mean[5]);
  estimate.covariance = m.covariance;
  return estimate;
}

}  // namespace simloc
