// Student's t from the regularized incomplete beta function I_x(a, b), evaluated by its continued
// fraction (modified Lentz); the quantile by bisection on the CDF. The bootstrap draws from
// splitmix64 (fully specified, unlike the standard distributions), so its intervals reproduce.
#include <mint/experiment/stats.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>

namespace mint::experiment {
namespace {

constexpr double kNaNv = std::numeric_limits<double>::quiet_NaN();

// The continued fraction of I_x(a, b) (converges fast for x < (a + 1) / (a + b + 2)).
double beta_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    const double dm = m;
    // Even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)).
    double num = dm * (b - dm) * x / ((a + 2 * dm - 1) * (a + 2 * dm));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    f *= d * c;
    // Odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    num = -(a + dm) * (a + b + dm) * x / ((a + 2 * dm) * (a + 2 * dm + 1));
    d = 1.0 + num * d;
    c = 1.0 + num / c;
    if (std::abs(d) < tiny) d = tiny;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    f *= step;
    if (std::abs(step - 1.0) < 1e-15) break;
  }
  return f;
}

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(log_front) * beta_fraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * beta_fraction(b, a, 1.0 - x) / b;  // I_x(a,b) = 1 - I_{1-x}(b,a)
}

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The q-quantile of sorted values, linear interpolation between order statistics (R's type 7).
double quantile_sorted(const std::vector<double>& sorted, double q) {
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

bool numerically_equal(double a, double b) noexcept {
  if (std::isnan(a) || std::isnan(b)) return false;
  if (a == b) return true;
  return std::abs(a - b) <= kRelativeTolerance * std::max(std::abs(a), std::abs(b));
}

const char* to_string(Interval i) noexcept { return i == Interval::bootstrap ? "bootstrap" : "student_t"; }

std::pair<double, double> bootstrap_mean_interval(const std::vector<double>& v, double confidence) {
  if (v.size() < 2) return {kNaNv, kNaNv};
  std::uint64_t state = 0x6d696e74ULL;  // "mint": a fixed seed, so the interval reproduces
  std::vector<double> means(kBootstrapResamples);
  for (auto& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) sum += v[splitmix64(state) % v.size()];
    m = sum / static_cast<double>(v.size());
  }
  std::sort(means.begin(), means.end());
  return {quantile_sorted(means, 0.5 - 0.5 * confidence), quantile_sorted(means, 0.5 + 0.5 * confidence)};
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::isfinite(p[i])) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(p.size(), kNaNv);
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[order[j]]));
    out[order[j]] = running;
  }
  return out;
}

double student_t_cdf(double t, double dof) {
  if (!std::isfinite(t)) return std::isnan(t) ? kNaNv : (t > 0 ? 1.0 : 0.0);
  const double tail = 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));  // P(T > |t|)
  return t >= 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) return kNaNv;
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, dof) < p && hi < 1e300) hi *= 2.0;
  for (int i = 0; i < 400 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Summary summarize(const std::vector<double>& values, double confidence, Interval interval) {
  Summary s;
  s.interval = interval;
  std::vector<double> finite;
  for (const double v : values)
    if (std::isfinite(v)) finite.push_back(v);
  s.n = finite.size();
  if (s.n == 0) return s;
  s.mean = std::accumulate(finite.begin(), finite.end(), 0.0) / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double squares = 0.0;
  for (const double v : finite) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  if (interval == Interval::bootstrap) {
    std::tie(s.ci_low, s.ci_high) = bootstrap_mean_interval(finite, confidence);
    return s;
  }
  const double half = student_t_quantile(0.5 + 0.5 * confidence, static_cast<double>(s.n - 1)) * s.sd /
                      std::sqrt(static_cast<double>(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

PairedTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d;
  bool all_equal = true;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) {
      d.push_back(a[i] - b[i]);
      all_equal = all_equal && numerically_equal(a[i], b[i]);
    }
  PairedTest r;
  r.n = d.size();
  if (d.empty()) return r;
  const Summary s = summarize(d);
  r.mean_difference = s.mean;
  if (r.n < 2) return r;
  if (all_equal) {
    r.equal = true;
    r.t = 0.0;
    r.p = 1.0;
    return r;
  }
  if (s.sd == 0.0) {
    r.p = s.mean == 0.0 ? 1.0 : 0.0;
    r.t = s.mean == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), s.mean);
    return r;
  }
  r.t = s.mean / (s.sd / std::sqrt(static_cast<double>(r.n)));
  r.p = 2.0 * (1.0 - student_t_cdf(std::abs(r.t), static_cast<double>(r.n - 1)));
  return r;
}

}  // namespace mint::experiment
