#pragma once
// A derivative-free minimiser for `mint tune`: Nelder–Mead in the unit box (each parameter's range
// mapped to [0, 1], points projected onto the box), restarted from a seeded random point when the
// simplex has collapsed, until the budget of evaluations is spent. docs/experiment.md "Tuning a
// loop" says why this and not NLopt.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace mint::experiment {

using Point = std::vector<double>;  // unit-box coordinates, each in [0, 1]

// Evaluates a batch of points (they may run in parallel) and returns one value each (NaN: no
// value, treated as +infinity). Returning fewer values than points stops the search (Ctrl-C).
using BatchObjective = std::function<std::vector<double>(const std::vector<Point>&)>;

struct NelderMeadOptions {
  std::size_t budget = 200;    // distinct points evaluated, at most
  std::uint64_t seed = 1;      // the restarts' random start points
  Point start;                 // the first start; empty: the centre of the box
  double initial_step = 0.25;  // the first simplex's edge (box units)
  double x_tolerance = 1e-3;   // restart once every vertex is this close to the best (box units, max norm)
  double f_tolerance = 1e-9;   // ... or the values of the simplex differ by less than this
};

struct NelderMeadResult {
  Point best;                   // unit-box coordinates
  double best_value = 0.0;      // +infinity when nothing had a value
  std::size_t evaluations = 0;  // distinct points evaluated
  std::size_t restarts = 0;     // starts after the first
  bool stopped = false;         // the objective stopped the search
};

// Reflection 1, expansion 2, contraction 0.5, shrink 0.5 (Lagarias et al. 1998). The first
// simplex and every shrink are evaluated as one batch; reflection, expansion and contraction one
// point at a time. A point seen before (exact coordinates) is not evaluated again. Deterministic
// for a given seed, start and objective.
NelderMeadResult nelder_mead(std::size_t dimensions, const BatchObjective& objective,
                             const NelderMeadOptions& options = {});

// The restarts' generator: splitmix64 (the same numbers on every platform, unlike <random>'s
// distributions), and a uniform double in [0, 1).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next();
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace mint::experiment
