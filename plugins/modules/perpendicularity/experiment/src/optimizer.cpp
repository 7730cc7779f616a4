#include <mint/experiment/optimizer.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace mint::experiment {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Point clamp(Point p) {
  for (double& x : p) x = std::clamp(x, 0.0, 1.0);
  return p;
}

// p + t (q - p), projected onto the box.
Point along(const Point& p, const Point& q, double t) {
  Point r(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) r[i] = p[i] + t * (q[i] - p[i]);
  return clamp(std::move(r));
}

class Search {
 public:
  Search(std::size_t n, const BatchObjective& f, const NelderMeadOptions& o) : n_(n), f_(f), o_(o) {}

  NelderMeadResult run() {
    SplitMix64 rng{o_.seed};
    Point start = o_.start.size() == n_ ? clamp(o_.start) : Point(n_, 0.5);
    while (!stopped_ && spent() < o_.budget && proposals_ < max_proposals()) {
      descend(start);
      if (stopped_ || spent() >= o_.budget) break;
      ++result_.restarts;
      for (double& x : start) x = rng.uniform();
    }
    result_.evaluations = seen_.size();
    result_.stopped = stopped_;
    return result_;
  }

 private:
  std::size_t spent() const { return seen_.size(); }
  // Points proposed, seen before or not: bounds the work when the search keeps meeting old points.
  std::size_t max_proposals() const { return 50 * o_.budget + 1000; }

  // Values of the points (evaluating the unseen ones as one batch, within the budget); points
  // left unevaluated by the budget or a stop get +infinity and set `stopped_` / `exhausted_`.
  std::vector<double> values(const std::vector<Point>& points) {
    proposals_ += points.size();
    if (proposals_ >= max_proposals()) exhausted_ = true;
    std::vector<Point> todo;
    for (const auto& p : points)
      if (!seen_.count(p) && std::find(todo.begin(), todo.end(), p) == todo.end()) todo.push_back(p);
    if (todo.size() > o_.budget - spent()) {
      todo.resize(o_.budget - spent());
      exhausted_ = true;
    }
    if (!todo.empty()) {
      const std::vector<double> v = f_(todo);
      if (v.size() < todo.size()) stopped_ = true;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double x = std::isnan(v[i]) ? kInf : double{v[i]};
        seen_[todo[i]] = x;
        if (x < result_.best_value || result_.best.empty()) {
          result_.best_value = x;
          result_.best = todo[i];
        }
      }
    }
    std::vector<double> out;
    for (const auto& p : points) {
      const auto it = seen_.find(p);
      out.push_back(it == seen_.end() ? kInf : it->second);
      if (it == seen_.end()) exhausted_ = true;
    }
    return out;
  }
  double value(const Point& p) { return values({p})[0]; }
  bool over() const { return stopped_ || exhausted_; }

  void descend(const Point& start) {
    std::vector<Point> simplex{start};
    for (std::size_t i = 0; i < n_; ++i) {
      Point v = start;
      v[i] = start[i] + o_.initial_step <= 1.0 ? start[i] + o_.initial_step : start[i] - o_.initial_step;
      simplex.push_back(clamp(std::move(v)));
    }
    std::vector<double> f = values(simplex);
    std::vector<std::size_t> order(n_ + 1);
    std::size_t stale = 0, before = spent();
    while (!over()) {
      // No new point in 20 iterations: the simplex walks among points seen before (the box's
      // faces); start again elsewhere.
      stale = spent() == before ? stale + 1 : 0;
      before = spent();
      if (stale > 20) return;
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
      std::vector<Point> s;
      std::vector<double> g;
      for (const auto i : order) s.push_back(simplex[i]), g.push_back(f[i]);
      simplex = std::move(s);
      f = std::move(g);
      if (collapsed(simplex, f)) return;
      Point centroid(n_, 0.0);
      for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t d = 0; d < n_; ++d) centroid[d] += simplex[i][d] / static_cast<double>(n_);
      const Point& worst = simplex[n_];
      const Point xr = along(centroid, worst, -1.0);
      const double fr = value(xr);
      if (over()) return;
      if (fr < f[0]) {
        const Point xe = along(centroid, worst, -2.0);
        const double fe = value(xe);
        if (over()) return;
        if (fe < fr) simplex[n_] = xe, f[n_] = fe;
        else simplex[n_] = xr, f[n_] = fr;
        continue;
      }
      if (fr < f[n_ - 1]) {
        simplex[n_] = xr, f[n_] = fr;
        continue;
      }
      const bool outside = fr < f[n_];
      const Point xc = outside ? along(centroid, xr, 0.5) : along(centroid, worst, 0.5);
      const double fc = value(xc);
      if (over()) return;
      if (fc < (outside ? fr : f[n_])) {
        simplex[n_] = xc, f[n_] = fc;
        continue;
      }
      std::vector<Point> shrunk;
      for (std::size_t i = 1; i <= n_; ++i) shrunk.push_back(along(simplex[0], simplex[i], 0.5));
      const std::vector<double> fs = values(shrunk);
      for (std::size_t i = 1; i <= n_; ++i) simplex[i] = shrunk[i - 1], f[i] = fs[i - 1];
    }
  }

  bool collapsed(const std::vector<Point>& simplex, const std::vector<double>& f) const {
    double size = 0.0;
    for (std::size_t i = 1; i < simplex.size(); ++i)
      for (std::size_t d = 0; d < n_; ++d) size = std::max(size, std::abs(simplex[i][d] - simplex[0][d]));
    const bool flat = std::isfinite(f.back()) && std::abs(f.back() - f.front()) <= o_.f_tolerance;
    return size <= o_.x_tolerance || flat;
  }

  std::size_t n_;
  const BatchObjective& f_;
  const NelderMeadOptions& o_;
  std::map<Point, double> seen_;
  NelderMeadResult result_{{}, kInf, 0, 0, false};
  bool stopped_ = false, exhausted_ = false;
  std::size_t proposals_ = 0;
};

}  // namespace

NelderMeadResult nelder_mead(std::size_t dimensions, const BatchObjective& objective,
                             const NelderMeadOptions& options) {
  if (dimensions == 0) return NelderMeadResult{{}, kInf, 0, 0, false};
  return Search(dimensions, objective, options).run();
}

}  // namespace mint::experiment
