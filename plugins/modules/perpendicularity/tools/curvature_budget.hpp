#pragma once
// `mint budget`'s curved-skin part: the layout's principle (curvature) error on the configured
// simulated part and on closed-form skins of a radius, its instrument error (the sensors'
// repeatability through the configured estimator, Monte Carlo), and the spot radius that
// minimises their sum over a range of radii (table, and a plot with gnuplot).
#include "perp_tools.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>

namespace mint::perp_tools {

struct CurvatureBudgetOptions {
  std::optional<double> radius_mm;  // --radius R: the part's radius (closed-form skins)
  std::uint64_t samples = 20000;    // Monte-Carlo samples of the instrument error
  std::uint64_t seed = 1;
  std::filesystem::path out_dir;  // the spot-radius table and plot; empty: none written
};

// Prints to `out`; returns false when nothing could be computed (the estimator refuses the
// layout, say), having said why.
bool curvature_budget(PerpTools& tools, const CurvatureBudgetOptions& options, std::ostream& out);

}  // namespace mint::perp_tools
