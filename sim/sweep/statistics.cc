#include "sim/sweep/statistics.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace simloc::sim {
namespace {

double Mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

double Variance(const std::vector<double>& v, double mean) {
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return v.size() > 1 ? ss / (v.size() - 1) : 0.0;
}

}  // namespace

SampleSummary Summarize(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("Summarize: empty sample");
  for (double x : values) {
    if (!std::isfinite(x)) throw std::invalid_argument("Summarize: non-finite value");
  }
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  s.mean = Mean(values);
  s.std = std::sqrt(Variance(values, s.mean));
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  const std::size_t mid = sorted.size() / 2;
  s.median = sorted.size() % 2 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  s.ci95_lo = s.ci95_hi = s.mean;
  if (s.n >= 2) {
    const boost::math::students_t t(s.n - 1);
    const double half = boost::math::quantile(boost::math::complement(t, 0.025)) * s.std / std::sqrt(s.n);
    s.ci95_lo = s.mean - half;
    s.ci95_hi = s.mean + half;
  }
  return s;
}

RateInterval WilsonInterval(int successes, int n, double confidence) {
  if (n <= 0 || successes < 0 || successes > n || !(confidence > 0 && confidence < 1)) {
    throw std::invalid_argument("WilsonInterval: needs 0 <= successes <= n, n > 0, confidence in (0, 1)");
  }
  const double z = boost::math::quantile(boost::math::complement(boost::math::normal(), (1 - confidence) / 2));
  const double p = static_cast<double>(successes) / n;
  const double d = 1 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / d;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / d;
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

WelchResult WelchTTest(const std::vector<double>& a, const std::vector<double>& b) {
  WelchResult r;
  if (a.size() < 2 || b.size() < 2) return r;
  const double ma = Mean(a), mb = Mean(b);
  const double va = Variance(a, ma), vb = Variance(b, mb);
  r.mean_difference = ma - mb;
  const double sa = va / a.size(), sb = vb / b.size();
  if (!(sa + sb > 0)) return r;
  r.valid = true;
  r.t = (ma - mb) / std::sqrt(sa + sb);
  r.df = (sa + sb) * (sa + sb) / (sa * sa / (a.size() - 1) + sb * sb / (b.size() - 1));
  const boost::math::students_t dist(r.df);
  r.p_two_sided = std::min(1.0, 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(r.t))));
  r.cohen_d = (ma - mb) / std::sqrt((va + vb) / 2);
  return r;
}

MannWhitneyResult MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitneyResult r;
  if (a.empty() || b.empty()) return r;
  const double na = a.size(), nb = b.size(), n = na + nb;
  // Pooled ranks, ties sharing their average rank.
  std::vector<std::pair<double, int>> pooled;  // value, sample (0 = a)
  for (double x : a) pooled.push_back({x, 0});
  for (double y : b) pooled.push_back({y, 1});
  std::sort(pooled.begin(), pooled.end());
  double rank_sum_a = 0, tie_term = 0;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double avg_rank = 0.5 * (i + 1 + j);  // ranks i+1 .. j
    const double t = j - i;
    tie_term += t * t * t - t;
    for (std::size_t k = i; k < j; ++k) {
      if (pooled[k].second == 0) rank_sum_a += avg_rank;
    }
    i = j;
  }
  r.u = rank_sum_a - na * (na + 1) / 2;
  r.rank_biserial = 2 * r.u / (na * nb) - 1;
  const double mean_u = na * nb / 2;
  const double var_u = na * nb / 12 * ((n + 1) - tie_term / (n * (n - 1)));
  if (!(var_u > 0)) return r;
  r.valid = true;
  const double diff = r.u - mean_u;
  const double corrected = diff > 0 ? std::max(0.0, diff - 0.5) : std::min(0.0, diff + 0.5);  // continuity
  r.z = corrected / std::sqrt(var_u);
  r.p_two_sided =
      std::min(1.0, 2 * boost::math::cdf(boost::math::complement(boost::math::normal(), std::fabs(r.z))));
  return r;
}

}  // namespace simloc::sim
