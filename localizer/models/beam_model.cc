// Beam mixture model with batched ray casting.
#include "localizer/models/beam_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <omp.h>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"

namespace simloc {

void BeamModelParams::ValidateOrThrow() const {
  auto fail = [](const char* key, const std::string& why) { throw InputError("", 0, key, why); };
  if (!(sigma_m > 0.0)) fail("sigma_m", "must be > 0");
  for (auto [v, k] : {std::pair{alpha_hit, "alpha_hit"}, {alpha_short, "alpha_short"}, {alpha_rand, "alpha_rand"},
                      {alpha_max, "alpha_max"}})
    if (!(v >= 0.0) || !std::isfinite(v)) fail(k, "must be a finite number >= 0");
  if (alpha_hit + alpha_short + alpha_rand + alpha_max <= 0.0) fail("alpha_hit", "all mixture weights are 0");
  if (alpha_rand <= 0.0 && alpha_max <= 0.0)
    fail("alpha_rand", "alpha_rand or alpha_max must be > 0, or one bad beam vetoes a correct particle");
  if (alpha_short > 0.0 && !(lambda_short_per_m > 0.0)) fail("lambda_short_per_m", "must be > 0");
  if (max_beams < 0) fail("max_beams", "must be >= 0");
  if (!(max_range_m > 0.0)) fail("max_range_m", "must be > 0");
  if (!(min_range_m >= 0.0) || min_range_m >= max_range_m) fail("min_range_m", "must be in [0, max_range_m)");
  if (!(log_likelihood_scale > 0.0)) fail("log_likelihood_scale", "must be > 0");
  if (!(truncate_sigmas >= 0.0) || !std::isfinite(truncate_sigmas)) fail("truncate_sigmas", "must be a finite number >= 0");
  if (particles_per_chunk <= 0) fail("particles_per_chunk", "must be > 0");
}

BeamModelParams CoagBeamModelParams() {
  BeamModelParams p;
  p.sigma_m = 1.0;
  p.alpha_hit = 0.05;
  p.alpha_short = 0.0;
  p.alpha_rand = 0.001;
  p.alpha_max = 0.005;
  return p;
}

namespace {

// The mixture's constant factors, computed once per scan instead of once per beam.
struct BeamTerms {
  double c_hit = 0, inv_two_sigma2 = 0, c_short = 0, lambda = 0, c_rand = 0, c_max = 0;
  BeamTerms(const BeamModelParams& p, double z_max_m)
      : c_hit(p.alpha_hit / (p.sigma_m * std::sqrt(2 * std::numbers::pi))),
        inv_two_sigma2(0.5 / (p.sigma_m * p.sigma_m)),
        c_short(p.alpha_short * p.lambda_short_per_m),
        lambda(p.lambda_short_per_m),
        c_rand(p.alpha_rand / z_max_m),
        c_max(p.alpha_max) {
    InitSkips();
  }

  // Below these exponents the Gaussian part is under 1e-17 of the floor term (random or max), so adding it
  // cannot change the sum in double precision and its exp is skipped. -inf when that floor is 0.
  double skip_exponent_rand = -std::numeric_limits<double>::infinity();
  double skip_exponent_max = -std::numeric_limits<double>::infinity();
  void InitSkips() {
    if (c_hit > 0 && c_rand > 0) skip_exponent_rand = std::log(1e-17 * c_rand / c_hit);
    if (c_hit > 0 && c_max > 0) skip_exponent_max = std::log(1e-17 * c_max / c_hit);
  }

  // The mixture in linear space; the caller multiplies several beams before taking one log. Values outside
  // [kMinLinear, kMaxLinear] go through Log() instead, so that a product of a few hundred stays finite.
  static constexpr double kMinLinear = 1e-100, kMaxLinear = 1e100;
  // short_part: ShortPart(z, measured_max), which depends on the reading only, so callers compute it once.
  double Linear(double z, bool measured_max, double z_star, double short_part) const {
    const double d = z - z_star;
    const double hit_exponent = -d * d * inv_two_sigma2;
    const double skip = measured_max ? skip_exponent_max : skip_exponent_rand;
    double sum = c_hit > 0 && hit_exponent > skip ? c_hit * std::exp(hit_exponent) : 0.0;
    if (z < z_star) sum += short_part;
    return sum + (measured_max ? c_max : c_rand);
  }
  double ShortPart(double z, bool measured_max) const {
    return c_short > 0 && !measured_max ? c_short * std::exp(-lambda * z) : 0.0;
  }

  // Linear-space sum, one log; when the sum underflows (only possible with alpha_rand = 0 or alpha_max = 0),
  // the exact log-sum-exp of the parts.
  double Log(double z, bool measured_max, double z_star) const {
    const double d = z - z_star;
    const double hit_exponent = -d * d * inv_two_sigma2;
    double sum = c_hit > 0 ? c_hit * std::exp(hit_exponent) : 0.0;
    const bool short_ok = c_short > 0 && !measured_max && z < z_star;
    if (short_ok) sum += c_short * std::exp(-lambda * z);
    sum += measured_max ? c_max : c_rand;
    if (sum > 1e-300) return std::log(sum);
    constexpr double kNegInf = -std::numeric_limits<double>::infinity();
    double terms[3] = {c_hit > 0 ? std::log(c_hit) + hit_exponent : kNegInf,
                       short_ok ? std::log(c_short) - lambda * z : kNegInf, kNegInf};
    const double floor_term = measured_max ? c_max : c_rand;
    if (floor_term > 0) terms[2] = std::log(floor_term);
    double m = kNegInf;
    for (double t : terms) m = std::max(m, t);
    if (m == kNegInf) return kNegInf;
    double s = 0.0;
    for (double t : terms) s += std::exp(t - m);
    return m + std::log(s);
  }
};

}  // namespace

double BeamLogLikelihood(const BeamModelParams& params, double measured_m, bool measured_max, double predicted_m,
                         bool predicted_max, double z_max_m) {
  const double z = measured_max ? z_max_m : std::min(measured_m, z_max_m);
  const double z_star = predicted_max ? z_max_m : std::min(predicted_m, z_max_m);
  return BeamTerms(params, z_max_m).Log(z, measured_max, z_star);
}

std::vector<int> SelectBeams(int beam_count, int max_beams) {
  std::vector<int> beams;
  if (beam_count <= 0) return beams;
  if (max_beams <= 0 || max_beams >= beam_count) {
    for (int i = 0; i < beam_count; ++i) beams.push_back(i);
    return beams;
  }
  if (max_beams == 1) return {beam_count / 2};
  // Evenly spread, both ends included.
  for (int k = 0; k < max_beams; ++k)
    beams.push_back(static_cast<int>(std::lround(static_cast<double>(k) * (beam_count - 1) / (max_beams - 1))));
  beams.erase(std::unique(beams.begin(), beams.end()), beams.end());
  return beams;
}

BeamModel::BeamModel(std::shared_ptr<const Map> map, const BeamModelParams& params)
    : map_(std::move(map)), params_(params) {
  params_.ValidateOrThrow();
}

void BeamModel::LogLikelihoods(std::span<const LaserScan> scans, const ParticleSet& particles,
                               std::span<double> log_likelihood_out) const {
  const int n = static_cast<int>(particles.size());
  std::fill(log_likelihood_out.begin(), log_likelihood_out.end(), 0.0);
  if (scans.empty() || n == 0) return;
  // The beams of all scans, concatenated, share one budget of max_beams: evenly spread over the concatenation,
  // every scan of a sweep contributes beams at its own tilt, and a neighbouring scan's picks fall between
  // this one's (the spacing is not a divisor of the beam count), so the update costs the same as one scan.
  std::vector<int> first_beam_of_scan(scans.size() + 1, 0);
  double scan_max_range_m = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const LaserScan& scan = scans[s];
    first_beam_of_scan[s + 1] =
        first_beam_of_scan[s] + static_cast<int>(std::min(scan.angles_rad.size(), scan.ranges_m.size()));
    scan_max_range_m = std::min(scan_max_range_m, scan.max_range_m);
  }
  const double z_max = std::min(params_.max_range_m, scan_max_range_m);
  struct UsedBeam {
    int scan, beam;
  };
  std::vector<UsedBeam> beams;
  std::size_t s = 0;
  for (int g : SelectBeams(first_beam_of_scan.back(), params_.max_beams)) {
    while (g >= first_beam_of_scan[s + 1]) ++s;
    const LaserScan& scan = scans[s];
    const int b = g - first_beam_of_scan[s];
    // Beams shorter than min_range (self-hits) carry no information about the pose.
    const bool is_max = b < static_cast<int>(scan.max_range.size()) && scan.max_range[b];
    if (is_max || scan.ranges_m[b] >= params_.min_range_m) beams.push_back({static_cast<int>(s), b});
  }
  const int k = static_cast<int>(beams.size());
  if (k == 0) return;

  std::vector<Eigen::Vector3d> dir_laser(k);
  std::vector<double> measured(k);
  std::vector<uint8_t> measured_max(k);
  // Each beam's cast limit: max range for max-range readings, else the truncation point beyond the reading.
  std::vector<float> limit_m(k);
  for (int j = 0; j < k; ++j) {
    const LaserScan& scan = scans[beams[j].scan];
    const int b = beams[j].beam;
    dir_laser[j] = Eigen::Vector3d(std::cos(scan.angles_rad[b]), std::sin(scan.angles_rad[b]), 0.0);
    const bool flagged = b < static_cast<int>(scan.max_range.size()) && scan.max_range[b];
    measured_max[j] = flagged || scan.ranges_m[b] >= z_max;
    measured[j] = measured_max[j] ? z_max : std::min(static_cast<double>(scan.ranges_m[b]), z_max);
    const double limit = measured_max[j] || params_.truncate_sigmas <= 0.0
                             ? z_max
                             : std::min(z_max, measured[j] + params_.truncate_sigmas * params_.sigma_m);
    limit_m[j] = static_cast<float>(limit);
  }

  const BeamTerms terms(params_, z_max);
  std::vector<double> short_part(k);
  for (int j = 0; j < k; ++j) short_part[j] = terms.ShortPart(measured[j], measured_max[j]);
  const int threads = params_.threads > 0 ? params_.threads : omp_get_max_threads();
  const int chunk = params_.particles_per_chunk;
  // Beam-major: the rays of one beam from all particles of a chunk are neighbours, so consecutive walks cross the
  // same map blocks in the same direction (about 25 % faster than particle-major on the campus map).
  std::vector<Ray> rays(static_cast<std::size_t>(std::min(chunk, n)) * k);
  std::vector<float> ranges(rays.size());
  for (int first = 0; first < n; first += chunk) {
    const int count = std::min(chunk, n - first);
    const std::size_t num_rays = static_cast<std::size_t>(count) * k;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int p = 0; p < count; ++p) {
      const Eigen::Isometry3d T_world_base = particles.T_world_base(first + p);
      Eigen::Isometry3d T_world_laser = T_world_base * scans[beams[0].scan].T_base_laser;
      Eigen::Vector3f origin_m = T_world_laser.translation().cast<float>();
      for (int j = 0; j < k; ++j) {
        if (j > 0 && beams[j].scan != beams[j - 1].scan) {
          T_world_laser = T_world_base * scans[beams[j].scan].T_base_laser;
          origin_m = T_world_laser.translation().cast<float>();
        }
        Ray& ray = rays[static_cast<std::size_t>(j) * count + p];
        ray.origin_m = origin_m;
        // A rotation keeps the unit length of dir_laser.
        ray.direction = (T_world_laser.linear() * dir_laser[j]).cast<float>();
        ray.max_range_m = limit_m[j];
      }
    }
    map_->CastBatch(std::span<const Ray>(rays.data(), num_rays), z_max, std::span<float>(ranges.data(), num_rays),
                    params_.threads);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int p = 0; p < count; ++p) {
      // Products of a few beams' linear values, folded into the log sum before they leave [1e-150, 1e150]: one
      // log per ~30 beams instead of one per beam.
      double log_sum = 0.0, product = 1.0;
      for (int j = 0; j < k; ++j) {
        const float r = ranges[static_cast<std::size_t>(j) * count + p];
        // No hit within the limit: the prediction is beyond it (or at max range when the limit is z_max).
        const double z_star = r >= 0.0f ? std::min(static_cast<double>(r), z_max) : static_cast<double>(limit_m[j]);
        const double v = terms.Linear(measured[j], measured_max[j], z_star, short_part[j]);
        if (v >= BeamTerms::kMinLinear && v <= BeamTerms::kMaxLinear) {
          product *= v;
          if (product < 1e-150 || product > 1e150) {
            log_sum += std::log(product);
            product = 1.0;
          }
        } else {
          log_sum += terms.Log(measured[j], measured_max[j], z_star);
        }
      }
      log_sum += std::log(product);
      log_likelihood_out[first + p] = params_.log_likelihood_scale * log_sum;
    }
  }
}

}  // namespace simloc
