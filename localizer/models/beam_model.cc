// Beam mixture model with batched ray casting.
#include "localizer/models/beam_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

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

// The sum of log p(z_j | z*_j) over the beams [first, last), the unmeasured ones left out, with z*_j =
// z_star_at(j): products of the beams' linear values, folded into the log sum before they leave [1e-150, 1e150],
// so one log per ~30 beams instead of one per beam; values outside BeamTerms' linear range go through Log.
template <class Prep, class PredictedAt>
double FusedLogSum(const Prep& prep, const BeamTerms& terms, std::size_t first, std::size_t last,
                   PredictedAt z_star_at) {
  double log_sum = 0.0, product = 1.0;
  for (std::size_t j = first; j < last; ++j) {
    if (prep.unmeasured[j]) continue;
    const double z_star = z_star_at(j);
    const double v = terms.Linear(prep.measured[j], prep.measured_max[j], z_star, prep.short_part[j]);
    if (v >= BeamTerms::kMinLinear && v <= BeamTerms::kMaxLinear) {
      product *= v;
      if (product < 1e-150 || product > 1e150) {
        log_sum += std::log(product);
        product = 1.0;
      }
    } else {
      log_sum += terms.Log(prep.measured[j], prep.measured_max[j], z_star);
    }
  }
  return log_sum + std::log(product);
}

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

BeamExpectation ExpectedBeamLogLikelihood(const BeamModelParams& params, double predicted_m, bool predicted_max,
                                          double z_max_m) {
  const BeamTerms terms(params, z_max_m);
  const double z_star = predicted_max ? z_max_m : std::clamp(predicted_m, 0.0, z_max_m);
  // The mixture read as a generative model: with probability alpha_hit / total a reading N(z*, sigma) (at or
  // beyond z_max: a max reading, below 0: 0), alpha_short / total an exponential reading truncated to [0, z*],
  // alpha_rand / total a uniform one on [0, z_max], alpha_max / total a max reading. Midpoint rules on fixed
  // grids (41 points over +-5 sigma, 64 over the short part, 400 over the uniform part) keep the error far
  // below the margins the health signal uses (docs/localizer.md).
  const double total = params.alpha_hit + params.alpha_short + params.alpha_rand + params.alpha_max;
  double mean = 0.0, hit = 0.0;
  auto add = [&](double probability, double z, bool is_max) {
    if (probability <= 0.0) return;
    if (!is_max && z >= z_max_m) is_max = true;
    const double zz = is_max ? z_max_m : std::max(0.0, z);
    mean += probability * terms.Log(zz, is_max, z_star);
    // The hit part explains the reading best when it is the largest of the parts.
    const double d = zz - z_star;
    const double hit_part = terms.c_hit * std::exp(-d * d * terms.inv_two_sigma2);
    const double short_part = !is_max && zz < z_star ? terms.ShortPart(zz, false) : 0.0;
    const double floor_part = is_max ? terms.c_max : terms.c_rand;
    if (hit_part > short_part && hit_part > floor_part) hit += probability;
  };
  if (params.alpha_hit > 0.0) {
    constexpr int kSteps = 41;
    const double sigma = params.sigma_m, lo = -5.0, step = 10.0 / kSteps;
    double norm = 0.0;
    std::vector<double> g(kSteps);
    for (int i = 0; i < kSteps; ++i) {
      const double u = lo + (i + 0.5) * step;
      g[i] = std::exp(-0.5 * u * u);
      norm += g[i];
    }
    for (int i = 0; i < kSteps; ++i)
      add(params.alpha_hit / total * g[i] / norm, z_star + (lo + (i + 0.5) * step) * sigma, false);
  }
  if (params.alpha_short > 0.0 && z_star > 0.0) {
    constexpr int kSteps = 64;
    const double lambda = params.lambda_short_per_m, step = z_star / kSteps;
    const double mass = 1.0 - std::exp(-lambda * z_star);
    for (int i = 0; i < kSteps; ++i) {
      const double a = i * step, b = a + step;
      const double pi = (std::exp(-lambda * a) - std::exp(-lambda * b)) / mass;
      add(params.alpha_short / total * pi, 0.5 * (a + b), false);
    }
  }
  if (params.alpha_rand > 0.0) {
    constexpr int kSteps = 400;
    const double step = z_max_m / kSteps;
    for (int i = 0; i < kSteps; ++i) add(params.alpha_rand / total / kSteps, (i + 0.5) * step, false);
  }
  add(params.alpha_max / total, z_max_m, true);
  return {mean, hit};
}

// The per-beam inputs of one BeamSet that the cast and the score share.
struct BeamModel::Prepared {
  double z_max = 0.0;
  std::vector<double> measured;
  std::vector<uint8_t> measured_max;
  std::vector<uint8_t> unmeasured;  // NaN range: cast to z_max, score 0
  // Each beam's cast limit: max range for max-range readings, else the truncation point beyond the reading.
  std::vector<float> limit_m;
  std::vector<double> short_part;
};

BeamModel::Prepared BeamModel::Prepare(const BeamSet& beams) const {
  Prepared prep;
  prep.z_max = std::min(params_.max_range_m, beams.max_range_m);
  const std::size_t k = beams.size();
  prep.measured.resize(k);
  prep.measured_max.resize(k);
  prep.unmeasured.resize(k);
  prep.limit_m.resize(k);
  prep.short_part.resize(k);
  const BeamTerms terms(params_, prep.z_max);
  for (std::size_t j = 0; j < k; ++j) {
    prep.unmeasured[j] = std::isnan(beams.range_m[j]);
    prep.measured_max[j] = !prep.unmeasured[j] && (beams.no_return[j] || beams.range_m[j] >= prep.z_max);
    prep.measured[j] = prep.measured_max[j] || prep.unmeasured[j]
                           ? prep.z_max
                           : std::min(static_cast<double>(beams.range_m[j]), prep.z_max);
    const double limit = prep.measured_max[j] || prep.unmeasured[j] || params_.truncate_sigmas <= 0.0
                             ? prep.z_max
                             : std::min(prep.z_max, prep.measured[j] + params_.truncate_sigmas * params_.sigma_m);
    prep.limit_m[j] = static_cast<float>(limit);
    prep.short_part[j] = terms.ShortPart(prep.measured[j], prep.measured_max[j]);
  }
  return prep;
}

BeamModel::BeamModel(std::shared_ptr<const Map> map, const BeamModelParams& params)
    : map_(std::move(map)), params_(params) {
  params_.ValidateOrThrow();
}

BeamSet BeamModel::SelectBeams(std::span<const LaserScan> scans) const {
  // The beams of all scans, concatenated, share one budget of max_beams: evenly spread over the concatenation,
  // every scan of a sweep contributes beams at its own tilt, and a neighbouring scan's picks fall between
  // this one's (the spacing is not a divisor of the beam count), so the update costs the same as one scan.
  const std::vector<int> first = FirstBeamOfScans(scans);
  std::vector<int> used;
  std::size_t s = 0;
  for (int g : simloc::SelectBeams(first.back(), params_.max_beams)) {
    while (g >= first[s + 1]) ++s;
    const LaserScan& scan = scans[s];
    const int b = g - first[s];
    // Beams shorter than min_range (self-hits) carry no information about the pose, and neither do beams the
    // sensor flagged invalid (dropouts): scored as max readings they would pull the cloud into open space.
    const uint8_t flag = b < static_cast<int>(scan.max_range.size()) ? scan.max_range[b] : LaserScan::kBeamHit;
    if (flag == LaserScan::kBeamInvalid) continue;
    if (flag == LaserScan::kBeamNoReturn || scan.ranges_m[b] >= params_.min_range_m) used.push_back(g);
  }
  return BeamSetFromScans(scans, used);
}

void BeamModel::CastChunk(const BeamSet& beams, const Prepared& prep, const ParticleSet& particles, int first,
                          int count, std::vector<Ray>& rays, std::vector<float>& ranges) const {
  const int k = static_cast<int>(beams.size());
  const std::size_t num_rays = static_cast<std::size_t>(count) * k;
  const int threads = params_.threads > 0 ? params_.threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int p = 0; p < count; ++p) {
    const Eigen::Isometry3d T_world_base = particles.T_world_base(first + p);
    // Beams of one scan share their laser pose: compose it once per particle and scan.
    Eigen::Isometry3d T_world_laser = T_world_base * beams.T_base_laser[beams.scan[0]];
    Eigen::Vector3f origin_m = T_world_laser.translation().cast<float>();
    for (int j = 0; j < k; ++j) {
      if (j > 0 && beams.scan[j] != beams.scan[j - 1]) {
        T_world_laser = T_world_base * beams.T_base_laser[beams.scan[j]];
        origin_m = T_world_laser.translation().cast<float>();
      }
      Ray& ray = rays[static_cast<std::size_t>(j) * count + p];
      ray.origin_m = origin_m;
      // A rotation keeps the unit length of the direction.
      ray.direction = (T_world_laser.linear() * beams.direction_laser[j]).cast<float>();
      ray.max_range_m = prep.limit_m[j];
    }
  }
  map_->CastBatch(std::span<const Ray>(rays.data(), num_rays), prep.z_max, std::span<float>(ranges.data(), num_rays),
                  params_.threads);
  // No hit within the limit: the prediction is beyond it (or at max range when the limit is z_max).
  const float z_max = static_cast<float>(prep.z_max);
  for (std::size_t i = 0; i < num_rays; ++i) {
    const float r = ranges[i];
    ranges[i] = r >= 0.0f ? std::min(r, z_max) : prep.limit_m[i / count];
  }
}

void BeamModel::ForEachChunk(const BeamSet& beams, const Prepared& prep, const ParticleSet& particles,
                             const std::function<void(int first, int count, const std::vector<float>& z_star)>& use) const {
  const int n = static_cast<int>(particles.size());
  const int k = static_cast<int>(beams.size());
  const int chunk = params_.particles_per_chunk;
  // Beam-major: the rays of one beam from all particles of a chunk are neighbours, so consecutive walks cross the
  // same map blocks in the same direction (about 25 % faster than particle-major on the campus map).
  std::vector<Ray> rays(static_cast<std::size_t>(std::min(chunk, n)) * k);
  std::vector<float> ranges(rays.size());
  for (int first = 0; first < n; first += chunk) {
    const int count = std::min(chunk, n - first);
    CastChunk(beams, prep, particles, first, count, rays, ranges);
    use(first, count, ranges);
  }
}

void BeamModel::PredictRanges(const BeamSet& beams, const ParticleSet& particles,
                              std::span<float> predicted_m_out) const {
  const int n = static_cast<int>(particles.size());
  const int k = static_cast<int>(beams.size());
  if (predicted_m_out.size() != static_cast<std::size_t>(n) * k)
    throw std::invalid_argument("BeamModel::PredictRanges: one output per particle and beam");
  if (n == 0 || k == 0) return;
  ForEachChunk(beams, Prepare(beams), particles, [&](int first, int count, const std::vector<float>& z_star) {
    for (int p = 0; p < count; ++p)
      for (int j = 0; j < k; ++j)
        predicted_m_out[static_cast<std::size_t>(first + p) * k + j] = z_star[static_cast<std::size_t>(j) * count + p];
  });
}

void BeamModel::ScoreBeams(const BeamSet& beams, std::span<const float> predicted_m,
                           std::span<double> beam_log_likelihood_out) const {
  const std::size_t k = beams.size();
  if (predicted_m.size() != beam_log_likelihood_out.size() || (k > 0 && predicted_m.size() % k != 0) ||
      (k == 0 && !predicted_m.empty()))
    throw std::invalid_argument("BeamModel::ScoreBeams: one block of beams.size() predictions per pose, one output each");
  if (k == 0) return;
  const Prepared prep = Prepare(beams);
  const BeamTerms terms(params_, prep.z_max);
  // Most predictions of a sharp model are far from the reading: there the hit part c_hit exp(e) is below
  // 2^-54 of the next part of Log's sum (the short part when it applies, else the floor), so adding it leaves
  // the rounded sum unchanged, and Log returns the log of the rest, which depends on the beam only. Per beam:
  // the exponent below which that holds (with a factor e of margin for exp's rounding) and the log it gives;
  // every value equals terms.Log's to the bit.
  struct Far {
    double below_exponent = -std::numeric_limits<double>::infinity();  // no short part (z >= z_star)
    double log_sum = 0.0;
    double below_exponent_short = -std::numeric_limits<double>::infinity();  // with the short part
    double log_sum_short = 0.0;
  };
  std::vector<Far> far(k);
  constexpr double kTwoPowMinus55 = 0x1p-55;
  for (std::size_t j = 0; j < k; ++j) {
    if (prep.unmeasured[j] || !(terms.c_hit > 0.0)) continue;
    const bool mm = prep.measured_max[j];
    const double floor_term = mm ? terms.c_max : terms.c_rand;
    if (floor_term > 1e-300) {
      far[j].below_exponent = std::log(kTwoPowMinus55 * floor_term / terms.c_hit) - 1.0;
      far[j].log_sum = std::log(floor_term);
    }
    if (terms.c_short > 0.0 && !mm) {
      const double short_part = terms.c_short * std::exp(-terms.lambda * prep.measured[j]);
      const double sum = short_part + floor_term;
      if (short_part > 0.0 && sum > 1e-300) {
        far[j].below_exponent_short = std::log(kTwoPowMinus55 * short_part / terms.c_hit) - 1.0;
        far[j].log_sum_short = std::log(sum);
      }
    }
  }
  const double scale = params_.log_likelihood_scale;
  const std::size_t poses = predicted_m.size() / k;
  for (std::size_t p = 0; p < poses; ++p) {
    const float* predicted = predicted_m.data() + p * k;
    double* out = beam_log_likelihood_out.data() + p * k;
    for (std::size_t j = 0; j < k; ++j) {
      if (prep.unmeasured[j]) {
        out[j] = 0.0;
        continue;
      }
      const double z = prep.measured[j], z_star = static_cast<double>(predicted[j]);
      const double d = z - z_star;
      const double hit_exponent = -d * d * terms.inv_two_sigma2;
      const bool short_ok = terms.c_short > 0 && !prep.measured_max[j] && z < z_star;
      if (short_ok ? hit_exponent < far[j].below_exponent_short : hit_exponent < far[j].below_exponent)
        out[j] = scale * (short_ok ? far[j].log_sum_short : far[j].log_sum);
      else
        out[j] = scale * terms.Log(z, prep.measured_max[j], z_star);
    }
  }
}

BeamFit BeamModel::Fit(const BeamSet& beams, std::span<const float> predicted_m) const {
  BeamFit fit;
  const std::size_t k = beams.size();
  if (predicted_m.size() != k) throw std::invalid_argument("BeamModel::Fit: one prediction per beam");
  const Prepared prep = Prepare(beams);
  const BeamTerms terms(params_, prep.z_max);
  double sum = 0.0, expected = 0.0;
  int hits = 0;
  for (std::size_t j = 0; j < k; ++j) {
    if (prep.unmeasured[j]) continue;
    const double z = prep.measured[j], z_star = predicted_m[j];
    sum += terms.Log(z, prep.measured_max[j], z_star);
    const bool predicted_max = z_star >= prep.z_max;
    expected += ExpectedBeamLogLikelihood(params_, z_star, predicted_max, prep.z_max).mean_log_likelihood;
    const double d = z - z_star;
    const double hit_part = terms.c_hit * std::exp(-d * d * terms.inv_two_sigma2);
    const double short_part = !prep.measured_max[j] && z < z_star ? prep.short_part[j] : 0.0;
    const double floor_part = prep.measured_max[j] ? terms.c_max : terms.c_rand;
    hits += hit_part > short_part && hit_part > floor_part;
    ++fit.beams;
  }
  if (fit.beams == 0) return fit;
  fit.mean_log_likelihood = sum / fit.beams;
  fit.expected_mean_log_likelihood = expected / fit.beams;
  fit.hit_share = static_cast<double>(hits) / fit.beams;
  return fit;
}

void BeamModel::LogLikelihoods(const BeamSet& beams, const ParticleSet& particles,
                               std::span<double> log_likelihood_out) const {
  const int n = static_cast<int>(particles.size());
  if (log_likelihood_out.size() != particles.size())
    throw std::invalid_argument("BeamModel::LogLikelihoods: one output per particle");
  std::fill(log_likelihood_out.begin(), log_likelihood_out.end(), 0.0);
  const int k = static_cast<int>(beams.size());
  if (k == 0 || n == 0) return;
  const Prepared prep = Prepare(beams);
  const BeamTerms terms(params_, prep.z_max);
  const int threads = params_.threads > 0 ? params_.threads : omp_get_max_threads();
  ForEachChunk(beams, prep, particles, [&](int first, int count, const std::vector<float>& ranges) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int p = 0; p < count; ++p) {
      const double log_sum = FusedLogSum(prep, terms, 0, static_cast<std::size_t>(k), [&](std::size_t j) {
        return static_cast<double>(ranges[j * static_cast<std::size_t>(count) + static_cast<std::size_t>(p)]);
      });
      log_likelihood_out[first + p] = params_.log_likelihood_scale * log_sum;
    }
  });
}

void BeamModel::ScoreBeamGroups(const BeamSet& beams, std::span<const float> predicted_m,
                                std::span<const std::size_t> group_first,
                                std::span<double> group_log_likelihood_out) const {
  const std::size_t k = beams.size();
  CheckBeamGroups(k, predicted_m.size(), group_first, group_log_likelihood_out.size());
  if (k == 0) return;
  const Prepared prep = Prepare(beams);
  const BeamTerms terms(params_, prep.z_max);
  const std::size_t groups = group_first.size() - 1, poses = predicted_m.size() / k;
  for (std::size_t p = 0; p < poses; ++p) {
    const float* predicted = predicted_m.data() + p * k;
    for (std::size_t g = 0; g < groups; ++g) {
      const double log_sum = FusedLogSum(prep, terms, group_first[g], group_first[g + 1],
                                         [&](std::size_t j) { return static_cast<double>(predicted[j]); });
      group_log_likelihood_out[p * groups + g] = params_.log_likelihood_scale * log_sum;
    }
  }
}

}  // namespace simloc
