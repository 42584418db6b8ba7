// Grid-approximated QT clustering and cluster moments.
#include "localizer/filter/clustering.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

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
  double weight = 0.0;
  double score = 0.0;
  std::vector<uint32_t> members;
  bool taken = false;
};

}  // namespace

void ClusteringParams::ValidateOrThrow() const {
  if (!(max_diameter_m > 0.0)) throw InputError("", 0, "max_diameter_m", "must be > 0");
  if (!(cell_m > 0.0) || cell_m > max_diameter_m) throw InputError("", 0, "cell_m", "must be in (0, max_diameter_m]");
}

std::vector<ParticleCluster> ClusterParticles(const ParticleSet& particles, std::span<const double> weights,
                                              const ClusteringParams& params) {
  std::vector<Cell> cells;
  std::unordered_map<CellKey, uint32_t> index_of;
  index_of.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const int64_t ix = static_cast<int64_t>(std::floor(particles.x_m[i] / params.cell_m));
    const int64_t iy = static_cast<int64_t>(std::floor(particles.y_m[i] / params.cell_m));
    const int64_t iz = static_cast<int64_t>(std::floor(particles.z_m[i] / params.cell_m));
    auto [it, inserted] = index_of.try_emplace(KeyOf(ix, iy, iz), static_cast<uint32_t>(cells.size()));
    if (inserted) {
      Cell cell;
      cell.ix = ix;
      cell.iy = iy;
      cell.iz = iz;
      cells.push_back(std::move(cell));
    }
    Cell& cell = cells[it->second];
    cell.weight += weights[i];
    cell.members.push_back(static_cast<uint32_t>(i));
  }
  // Integer offsets of the cells whose centres lie within the radius.
  const double radius_cells = 0.5 * params.max_diameter_m / params.cell_m;
  const int reach = static_cast<int>(std::floor(radius_cells));
  std::vector<Eigen::Vector3i> offsets;
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dz = -reach; dz <= reach; ++dz)
        if (dx * dx + dy * dy + dz * dz <= radius_cells * radius_cells + 1e-9) offsets.emplace_back(dx, dy, dz);
  auto neighbours = [&](const Cell& c, auto&& visit) {
    for (const auto& o : offsets) {
      auto it = index_of.find(KeyOf(c.ix + o.x(), c.iy + o.y(), c.iz + o.z()));
      if (it != index_of.end()) visit(it->second);
    }
  };
  for (Cell& c : cells) neighbours(c, [&](uint32_t j) { c.score += cells[j].weight; });
  std::vector<uint32_t> order(cells.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    if (cells[a].score != cells[b].score) return cells[a].score > cells[b].score;
    return KeyOf(cells[a].ix, cells[a].iy, cells[a].iz) < KeyOf(cells[b].ix, cells[b].iy, cells[b].iz);
  });
  std::vector<ParticleCluster> clusters;
  for (uint32_t seed : order) {
    if (cells[seed].taken) continue;
    ParticleCluster cluster;
    neighbours(cells[seed], [&](uint32_t j) {
      Cell& c = cells[j];
      if (c.taken) return;
      c.taken = true;
      cluster.weight += c.weight;
      cluster.indices.insert(cluster.indices.end(), c.members.begin(), c.members.end());
    });
    std::sort(cluster.indices.begin(), cluster.indices.end());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double w_sum = 0.0;
    for (uint32_t i : cluster.indices) {
      sum += weights[i] * Eigen::Vector3d(particles.x_m[i], particles.y_m[i], particles.z_m[i]);
      w_sum += weights[i];
    }
    if (w_sum > 0.0) {
      cluster.centroid_m = sum / w_sum;
    } else {
      for (uint32_t i : cluster.indices) cluster.centroid_m += Eigen::Vector3d(particles.x_m[i], particles.y_m[i], particles.z_m[i]);
      cluster.centroid_m /= static_cast<double>(cluster.indices.size());
    }
    clusters.push_back(std::move(cluster));
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const ParticleCluster& a, const ParticleCluster& b) { return a.weight > b.weight; });
  return clusters;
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
  const auto clusters = ClusterParticles(particles, weights, params);
  const PoseMoments m = ComputePoseMoments(particles, weights, clusters.front().indices);
  estimate.valid = true;
  estimate.T_world_base = MakePose(m.mean[0], m.mean[1], m.mean[2], m.mean[3], m.mean[4], m.mean[5]);
  estimate.covariance = m.covariance;
  return estimate;
}

}  // namespace simloc
