// Likelihood-field (endpoint) model on a 3-D distance field (see likelihood_field_model.h).
#include "localizer/models/likelihood_field_model.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/models/beam_model.h"

namespace simloc {

void LikelihoodFieldModelParams::ValidateOrThrow() const {
  field.ValidateOrThrow();
  auto fail = [](const char* key, const std::string& why) { throw InputError("", 0, key, why); };
  if (!(sigma_m > 0.0) || !std::isfinite(sigma_m)) fail("sigma_m", "must be a finite number > 0");
  if (!(alpha_hit >= 0.0) || !std::isfinite(alpha_hit)) fail("alpha_hit", "must be a finite number >= 0");
  if (!(alpha_rand > 0.0) || !std::isfinite(alpha_rand))
    fail("alpha_rand", "must be a finite number > 0, or one bad beam vetoes a correct particle");
  if (max_beams < 0) fail("max_beams", "must be >= 0");
  if (!(max_range_m > 0.0) || !std::isfinite(max_range_m)) fail("max_range_m", "must be a finite number > 0");
  if (!(min_range_m >= 0.0) || min_range_m >= max_range_m) fail("min_range_m", "must be in [0, max_range_m)");
  if (!(log_likelihood_scale > 0.0) || !std::isfinite(log_likelihood_scale))
    fail("log_likelihood_scale", "must be a finite number > 0");
}

double EndpointLogLikelihood(const LikelihoodFieldModelParams& p, double distance_m, double z_max_m) {
  const double hit = p.alpha_hit / (p.sigma_m * std::sqrt(2 * std::numbers::pi)) *
                     std::exp(-0.5 * distance_m * distance_m / (p.sigma_m * p.sigma_m));
  return std::log(hit + p.alpha_rand / z_max_m);
}

LikelihoodFieldModel::LikelihoodFieldModel(std::shared_ptr<const Map> map, const LikelihoodFieldModelParams& params)
    : params_(params) {
  params_.ValidateOrThrow();
  if (!map) throw std::invalid_argument("LikelihoodFieldModel: map must not be null");
  field_ = std::make_shared<const DistanceField>(DistanceField::FromMap(*map, params_.field, params_.threads));
}

LikelihoodFieldModel::LikelihoodFieldModel(std::shared_ptr<const DistanceField> field,
                                           const LikelihoodFieldModelParams& params)
    : field_(std::move(field)), params_(params) {
  params_.ValidateOrThrow();
  if (!field_) throw std::invalid_argument("LikelihoodFieldModel: field must not be null");
}

double LikelihoodFieldModel::ZMax(const BeamSet& beams) const { return std::min(params_.max_range_m, beams.max_range_m); }

bool LikelihoodFieldModel::Scored(const BeamSet& beams, std::size_t j) const {
  const float r = beams.range_m[j];
  return !beams.no_return[j] && std::isfinite(r) && r >= params_.min_range_m && r < ZMax(beams);
}

BeamSet LikelihoodFieldModel::SelectBeams(std::span<const LaserScan> scans) const {
  // Only returns within [min_range_m, max_range_m) can be scored; the budget is spread evenly over them, over
  // the concatenation of the scans.
  const std::vector<int> first = FirstBeamOfScans(scans);
  double z_max = params_.max_range_m;
  for (const LaserScan& scan : scans) z_max = std::min(z_max, static_cast<double>(scan.max_range_m));
  std::vector<int> candidates;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const LaserScan& scan = scans[s];
    for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) {
      const uint8_t flag = b < scan.max_range.size() ? scan.max_range[b] : LaserScan::kBeamHit;
      const float r = scan.ranges_m[b];
      if (flag == LaserScan::kBeamHit && r >= params_.min_range_m && r < z_max)
        candidates.push_back(first[s] + static_cast<int>(b));
    }
  }
  std::vector<int> used;
  for (int c : simloc::SelectBeams(static_cast<int>(candidates.size()), params_.max_beams))
    used.push_back(candidates[c]);
  return BeamSetFromScans(scans, used);
}

namespace {

// The per-code log-likelihoods (scaled) of one update, and each scored beam's endpoint in its laser frame.
struct Prepared {
  std::array<double, 256> log_likelihood{};
  std::vector<int> beam;            // scored beams
  std::vector<Eigen::Vector3f> endpoint_laser_m;  // direction_laser * range, per scored beam
};

// Spreads the bits of v (< 2^16) to the even bit positions.
uint32_t SpreadBits(uint32_t v) {
  v = (v | (v << 8)) & 0x00FF00FFu;
  v = (v | (v << 4)) & 0x0F0F0F0Fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

// The particles in the order of a Z (Morton) curve over kTileM x-y tiles of the field, and by heading within a
// tile: particles close on the curve have their beam ends in the same part of the field (tens of MB for a
// campus), so the look-ups of a thread's block hit the caches far more often than in the set's own (random)
// order. A counting sort, O(N). Only the order of the work changes: every particle's sum is its own.
std::vector<uint32_t> SpatialOrder(const ParticleSet& particles, const DistanceField& field) {
  constexpr double kTileM = 2.0;
  constexpr int kYawBins = 8;
  const std::size_t n = particles.size();
  // A small set fits the caches in any order; the sort would cost more than it saves.
  if (n < 8192) {
    std::vector<uint32_t> identity(n);
    for (std::size_t i = 0; i < n; ++i) identity[i] = static_cast<uint32_t>(i);
    return identity;
  }
  const double x0 = field.origin_m().x(), y0 = field.origin_m().y();
  const double extent_x = field.nx() * field.resolution_m(), extent_y = field.ny() * field.resolution_m();
  // Tiles per axis at most 2^8 (a larger map gets larger tiles), so the key stays below 2^16 * kYawBins.
  const double tile_m = std::max({kTileM, extent_x / 256.0, extent_y / 256.0});
  const auto tiles = [&](double extent) { return std::max(1, static_cast<int>(std::ceil(extent / tile_m))); };
  const int tx = std::min(tiles(extent_x), 256), ty = std::min(tiles(extent_y), 256);
  uint32_t span = 1;
  while (span < static_cast<uint32_t>(std::max(tx, ty))) span <<= 1;
  const std::size_t buckets = static_cast<std::size_t>(span) * span * kYawBins;
  std::vector<uint32_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = std::clamp(static_cast<int>(std::floor((particles.x_m[i] - x0) / tile_m)), 0, tx - 1);
    const int iy = std::clamp(static_cast<int>(std::floor((particles.y_m[i] - y0) / tile_m)), 0, ty - 1);
    const double u = (particles.yaw_rad[i] + std::numbers::pi) / (2.0 * std::numbers::pi);
    const int yaw = std::clamp(static_cast<int>(std::floor(u * kYawBins)), 0, kYawBins - 1);
    key[i] = ((SpreadBits(static_cast<uint32_t>(ix)) | (SpreadBits(static_cast<uint32_t>(iy)) << 1)) * kYawBins) +
             static_cast<uint32_t>(yaw);
  }
  std::vector<uint32_t> start(buckets + 1, 0);
  for (uint32_t k : key) ++start[k + 1];
  for (std::size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  std::vector<uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[start[key[i]]++] = static_cast<uint32_t>(i);
  return order;
}

}  // namespace

void LikelihoodFieldModel::PredictRanges(const BeamSet& beams, const ParticleSet& particles,
                                         std::span<float> predicted_m_out) const {
  const std::size_t k = beams.size(), n = particles.size();
  if (predicted_m_out.size() != n * k)
    throw std::invalid_argument("LikelihoodFieldModel::PredictRanges: one output per particle and beam");
  const int threads = params_.threads > 0 ? params_.threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t p = 0; p < n; ++p) {
    const Eigen::Isometry3d T_world_base = particles.T_world_base(p);
    // The arithmetic of the fused path (LogLikelihoods), so both read the same voxels.
    int scan = -1;
    Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
    Eigen::Vector3f t = Eigen::Vector3f::Zero();
    for (std::size_t j = 0; j < k; ++j) {
      float& out = predicted_m_out[p * k + j];
      if (!Scored(beams, j)) {
        out = 0.0f;
        continue;
      }
      if (beams.scan[j] != scan) {
        scan = beams.scan[j];
        const Eigen::Isometry3d T_world_laser = T_world_base * beams.T_base_laser[scan];
        R = T_world_laser.linear().cast<float>();
        t = T_world_laser.translation().cast<float>();
      }
      const Eigen::Vector3f e =
          R * (beams.direction_laser[j] * static_cast<double>(beams.range_m[j])).cast<float>() + t;
      out = static_cast<float>(field_->Decode(field_->CodeAt(e.x(), e.y(), e.z())));
    }
  }
}

void LikelihoodFieldModel::ScoreBeams(const BeamSet& beams, std::span<const float> predicted_m,
                                      std::span<double> beam_log_likelihood_out) const {
  const std::size_t k = beams.size();
  if (predicted_m.size() != beam_log_likelihood_out.size() || (k > 0 && predicted_m.size() % k != 0) ||
      (k == 0 && !predicted_m.empty()))
    throw std::invalid_argument("LikelihoodFieldModel::ScoreBeams: one block of beams.size() values per pose");
  const double z_max = ZMax(beams);
  for (std::size_t i = 0; i < predicted_m.size(); ++i) {
    const std::size_t j = i % k;
    beam_log_likelihood_out[i] =
        Scored(beams, j) ? params_.log_likelihood_scale * EndpointLogLikelihood(params_, predicted_m[i], z_max) : 0.0;
  }
}

double ExpectedEndpointLogLikelihood(const LikelihoodFieldModelParams& p, double z_max_m, double truncation_m) {
  // The model's own story of a reading: with weight alpha_hit / (alpha_hit + alpha_rand) the endpoint lies off
  // the surface by |N(0, sigma^2)| along its normal, else anywhere up to the truncation (uniform); distances
  // beyond the truncation read it. Midpoint rule, 400 steps over each part.
  const double w_hit = p.alpha_hit / (p.alpha_hit + p.alpha_rand);
  constexpr int kSteps = 400;
  double hit = 0.0, mass = 0.0;
  const double hit_end = std::min(6.0 * p.sigma_m, truncation_m), hit_step = hit_end / kSteps;
  for (int i = 0; i < kSteps; ++i) {
    const double d = (i + 0.5) * hit_step;
    const double density = std::exp(-0.5 * d * d / (p.sigma_m * p.sigma_m));
    hit += density * EndpointLogLikelihood(p, d, z_max_m);
    mass += density;
  }
  hit /= mass;
  double uniform = 0.0;
  for (int i = 0; i < kSteps; ++i) uniform += EndpointLogLikelihood(p, (i + 0.5) * truncation_m / kSteps, z_max_m);
  uniform /= kSteps;
  return w_hit * hit + (1.0 - w_hit) * uniform;
}

BeamFit LikelihoodFieldModel::Fit(const BeamSet& beams, std::span<const float> predicted_m) const {
  BeamFit fit;
  if (predicted_m.size() != beams.size()) throw std::invalid_argument("LikelihoodFieldModel::Fit: one value per beam");
  const double z_max = ZMax(beams);
  const double c_hit = params_.alpha_hit / (params_.sigma_m * std::sqrt(2 * std::numbers::pi));
  const double c_rand = params_.alpha_rand / z_max;
  double sum = 0.0;
  int hits = 0;
  for (std::size_t j = 0; j < beams.size(); ++j) {
    if (!Scored(beams, j)) continue;
    const double d = predicted_m[j];
    sum += EndpointLogLikelihood(params_, d, z_max);
    hits += c_hit * std::exp(-0.5 * d * d / (params_.sigma_m * params_.sigma_m)) > c_rand;
    ++fit.beams;
  }
  if (fit.beams == 0) return fit;
  fit.mean_log_likelihood = sum / fit.beams;
  fit.expected_mean_log_likelihood = ExpectedEndpointLogLikelihood(params_, z_max, field_->truncation_m());
  fit.hit_share = static_cast<double>(hits) / fit.beams;
  return fit;
}

void LikelihoodFieldModel::LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                                          std::span<double> log_likelihood_out) const {
  const std::size_t n = particles.size();
  if (log_likelihood_out.size() != n)
    throw std::invalid_argument("LikelihoodFieldModel::LogLikelihoods: one output per particle");
  Prepared prep;
  const double z_max = ZMax(beams);
  for (int c = 0; c < 256; ++c)
    prep.log_likelihood[c] =
        params_.log_likelihood_scale * EndpointLogLikelihood(params_, field_->Decode(static_cast<uint8_t>(c)), z_max);
  for (std::size_t j = 0; j < beams.size(); ++j) {
    if (!Scored(beams, j)) continue;
    prep.beam.push_back(static_cast<int>(j));
    prep.endpoint_laser_m.push_back((beams.direction_laser[j] * static_cast<double>(beams.range_m[j])).cast<float>());
  }
  const std::size_t k = prep.beam.size();
  const int threads = params_.threads > 0 ? params_.threads : omp_get_max_threads();
  const DistanceField& field = *field_;
  const std::vector<uint32_t> order = SpatialOrder(particles, field);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t p = order[q];
    const Eigen::Isometry3d T_world_base = particles.T_world_base(p);
    int scan = -1;
    Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
    Eigen::Vector3f t = Eigen::Vector3f::Zero();
    double sum = 0.0;
    for (std::size_t b = 0; b < k; ++b) {
      const int j = prep.beam[b];
      if (beams.scan[j] != scan) {
        scan = beams.scan[j];
        const Eigen::Isometry3d T_world_laser = T_world_base * beams.T_base_laser[scan];
        R = T_world_laser.linear().cast<float>();
        t = T_world_laser.translation().cast<float>();
      }
      const Eigen::Vector3f e = R * prep.endpoint_laser_m[b] + t;
      sum += prep.log_likelihood[field.CodeAt(e.x(), e.y(), e.z())];
    }
    log_likelihood_out[p] = sum;
  }
}

}  // namespace simloc
