// `mint tune`'s search on closed forms: Nelder–Mead with restarts finds known minima in the box,
// keeps to the box, spends at most its budget and repeats itself for a seed.
#include <mint/experiment/optimizer.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace mint::experiment;

// Rosenbrock on x, y in [-2, 2] (box coordinates u -> 4u - 2): minimum 0 at (1, 1).
double rosenbrock(const Point& u) {
  const double x = 4 * u[0] - 2, y = 4 * u[1] - 2;
  return 100 * (y - x * x) * (y - x * x) + (1 - x) * (1 - x);
}

BatchObjective batch(double (*f)(const Point&), std::vector<Point>* log = nullptr, std::size_t* batches = nullptr) {
  return [f, log, batches](const std::vector<Point>& points) {
    std::vector<double> v;
    for (const auto& p : points) {
      if (log) log->push_back(p);
      v.push_back(f(p));
    }
    if (batches) ++*batches;
    return v;
  };
}

TEST(NelderMead, FindsTheRosenbrockMinimum) {
  NelderMeadOptions o;
  o.budget = 400;
  o.x_tolerance = 1e-6;
  const auto r = nelder_mead(2, batch(rosenbrock), o);
  EXPECT_NEAR(4 * r.best[0] - 2, 1.0, 1e-2);
  EXPECT_NEAR(4 * r.best[1] - 2, 1.0, 1e-2);
  EXPECT_LT(r.best_value, 1e-4);
  EXPECT_LE(r.evaluations, 400u);
}

// A bowl centred outside the box: the minimum in the box is on its face, at u0 = 1.
double outside(const Point& u) { return (u[0] - 1.5) * (u[0] - 1.5) + (u[1] - 0.3) * (u[1] - 0.3); }

TEST(NelderMead, KeepsToTheBoxAndFindsTheMinimumOnItsFace) {
  std::vector<Point> seen;
  NelderMeadOptions o;
  o.budget = 150;
  const auto r = nelder_mead(2, batch(outside, &seen), o);
  for (const auto& p : seen)
    for (const double x : p) {
      EXPECT_GE(x, 0.0);
      EXPECT_LE(x, 1.0);
    }
  EXPECT_NEAR(r.best[0], 1.0, 1e-9);
  EXPECT_NEAR(r.best[1], 0.3, 2e-3);
  EXPECT_EQ(seen.size(), r.evaluations);  // no point evaluated twice
  EXPECT_LE(r.evaluations, 150u);
}

// Two minima: restarts from seeded random points; the search is the same for the same seed.
double two_wells(const Point& u) {
  const double a = (u[0] - 0.2) * (u[0] - 0.2) + (u[1] - 0.2) * (u[1] - 0.2);
  const double b = (u[0] - 0.8) * (u[0] - 0.8) + (u[1] - 0.7) * (u[1] - 0.7) - 0.05;
  return std::min(a, b);
}

TEST(NelderMead, IsReproducibleForASeedAndRestartsWithinTheBudget) {
  std::vector<Point> first, again, other;
  NelderMeadOptions o;
  o.budget = 120;
  o.seed = 7;
  o.start = {0.1, 0.1};
  const auto r1 = nelder_mead(2, batch(two_wells, &first), o);
  const auto r2 = nelder_mead(2, batch(two_wells, &again), o);
  EXPECT_EQ(first, again);
  EXPECT_EQ(r1.best, r2.best);
  EXPECT_GE(r1.restarts, 1u);
  EXPECT_EQ(r1.evaluations, 120u);     // the whole budget, over several starts
  EXPECT_NEAR(r1.best[0], 0.8, 1e-2);  // a restart found the deeper well
  EXPECT_NEAR(r1.best[1], 0.7, 1e-2);
  o.seed = 8;
  nelder_mead(2, batch(two_wells, &other), o);
  EXPECT_NE(first, other);
}

double bowl3(const Point& u) {
  return (u[0] - 0.3) * (u[0] - 0.3) + (u[1] - 0.3) * (u[1] - 0.3) + (u[2] - 0.3) * (u[2] - 0.3);
}

TEST(NelderMead, TheFirstSimplexIsOneBatchAndFewerValuesStop) {
  std::size_t batches = 0;
  std::vector<Point> seen;
  NelderMeadOptions o;
  o.budget = 50;
  const auto r = nelder_mead(3, batch(bowl3, &seen, &batches), o);
  EXPECT_LT(batches, seen.size());  // the first simplex (4 points) came in one call
  ASSERT_GE(seen.size(), 4u);
  EXPECT_EQ(seen[0], (Point{0.5, 0.5, 0.5}));
  EXPECT_EQ(seen[1], (Point{0.75, 0.5, 0.5}));
  EXPECT_LT(r.best_value, 1e-3);
  std::size_t calls = 0;
  const auto stopped = nelder_mead(
      2,
      [&](const std::vector<Point>& p) {
        ++calls;
        return calls == 1 ? std::vector<double>(p.size(), 1.0) : std::vector<double>{};
      },
      o);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_EQ(calls, 2u);
  EXPECT_EQ(stopped.evaluations, 3u);
}

TEST(NelderMead, SplitMix64IsTheReferenceSequence) {
  SplitMix64 g{0};
  EXPECT_EQ(g.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(g.next(), 0x6e789e6aa1b965f4ULL);
}

}  // namespace
