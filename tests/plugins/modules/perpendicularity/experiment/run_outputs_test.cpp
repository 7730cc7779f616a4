// End to end on a synthetic run of the Fig. 8 pattern: metrics.json, plots, report.md,
// comparison; and the failure paths (no gnuplot, no run.csv, missing columns).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <mint/experiment/commands.hpp>
#include <mint/experiment/comparison.hpp>
#include <mint/experiment/pattern.hpp>
#include <mint/experiment/plots.hpp>

#include "synthetic_run.hpp"

using namespace mint::experiment;
namespace fs = std::filesystem;

namespace {

const fs::path kOut = fs::path(MINT_BINARY_DIR) / "test-output" / "experiment";
constexpr double kPi = 3.14159265358979323846;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double value(const FlatMetrics& m, const std::string& key) {
  for (const auto& [k, v] : m)
    if (k == key) return v;
  ADD_FAILURE() << "no key " << key;
  return std::nan("");
}

bool is_png(const fs::path& p) { return read(p).rfind("\x89PNG", 0) == 0; }

// 10 % -> 90 % rise time of x'' = wn^2 (1 - x) - 2 zeta wn x', from its closed form (bisection).
double second_order_rise_s(double zeta, double wn) {
  const double wd = wn * std::sqrt(1 - zeta * zeta), phi = std::acos(zeta);
  auto x = [&](double t) { return 1 - std::exp(-zeta * wn * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + phi); };
  auto first_crossing = [&](double level) {
    double lo = 0, hi = 1e-4;
    while (x(hi) < level) lo = hi, hi += 1e-4;
    for (int i = 0; i < 60; ++i) (x(0.5 * (lo + hi)) < level ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  };
  return first_crossing(0.9) - first_crossing(0.1);
}

class Fig8Synthetic : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pattern_ = read_pattern(std::string(MINT_SOURCE_DIR) + "/configs/patterns/paper_fig8.yaml");
  }
  static inline std::vector<PatternSegment> pattern_;
  static inline mint::testing::SyntheticRun options_{};
};

}  // namespace

TEST_F(Fig8Synthetic, MetricsMatchTheKnownDynamics) {
  const fs::path dir = kOut / "fig8_synthetic";
  mint::testing::write_synthetic_run(dir, pattern_, options_);
  std::ostringstream log, err;
  ASSERT_EQ(write_experiment_outputs(dir, ExperimentColumns{}, Tolerances{}, PlotOptions{}, log, err), 0) << err.str();
  const std::string json = read(dir / "metrics.json");
  const auto m = flatten_metrics_json(json, "metrics.json");

  // 1 deg steps of C against a 0.5 deg band: every step is followed fully, so the module's
  // second-order response shows itself: its rise time and exp(-zeta pi / sqrt(1 - zeta^2)).
  const double zeta = options_.zeta, wn = options_.wn_rad_s;
  EXPECT_NEAR(value(m, "rise_time_ms.rx"), 1000.0 * second_order_rise_s(zeta, wn), 3.0);
  EXPECT_NEAR(value(m, "overshoot_pct.rx"), 100.0 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)), 0.5);
  EXPECT_EQ(value(m, "steps.rx.steps"), 90.0);  // C moves 30 times with each A value
  EXPECT_EQ(value(m, "steps.ry.steps"), 90.0);
  EXPECT_EQ(value(m, "steps.rx.risen"), 90.0);
  EXPECT_EQ(value(m, "holds"), 121.0);
  EXPECT_NEAR(value(m, "duration_s"), 605.0, 0.02);
  // Settled long before each hold's last second: the residual is the dead zone's only.
  EXPECT_LT(value(m, "static_error_deg.rx.max"), 0.01);
  EXPECT_LE(value(m, "static_error_deg.ry.max"), 1.0 + 0.01);
  EXPECT_GT(value(m, "static_error_deg.ry.max"), 0.99);  // a 1 deg B step inside 1.5 deg is left alone
  EXPECT_DOUBLE_EQ(value(m, "within_tolerance_pct"), 100.0);
  // White noise of 0.4 deg on the raw estimate; the smoothed one is much quieter.
  EXPECT_NEAR(value(m, "noise_std_deg.rx.raw"), options_.noise_raw_deg, 0.02);
  EXPECT_NEAR(value(m, "noise_std_deg.ry.raw"), options_.noise_raw_deg, 0.02);
  EXPECT_LT(value(m, "noise_std_deg.rx.filtered"), 0.3 * options_.noise_raw_deg);
  EXPECT_EQ(value(m, "cycles"), std::round(605.0 / 0.012));
  EXPECT_EQ(value(m, "overruns"), 0.0);
  EXPECT_EQ(value(m, "wall_time_s"), 1.25);
  EXPECT_GT(value(m, "cycle_us.p99"), value(m, "cycle_us.p50"));
  EXPECT_NE(json.find("\"error_source\": {\n    \"rx\": \"perp.plane_rx_true_deg\""), std::string::npos);
  EXPECT_NE(json.find("\"missing_columns\": []"), std::string::npos);

  const std::string report = read(dir / "report.md");
  EXPECT_NE(report.find("280 (Fig. 10)"), std::string::npos);
  EXPECT_NE(report.find("1.2 (\"variance\""), std::string::npos);
  EXPECT_NE(report.find("0.20 (Kalman"), std::string::npos);
  EXPECT_NE(report.find("−0.0171"), std::string::npos);
  if (!program_available(gnuplot_program({}))) GTEST_SKIP() << "gnuplot not installed: images not checked";
  for (const char* f : {"fig9_deviation", "fig10_orientation", "fig11_difference"}) {
    EXPECT_TRUE(is_png(dir / "plots" / (std::string(f) + ".png"))) << f << "\n" << err.str();
    EXPECT_NE(read(dir / "plots" / (std::string(f) + ".svg")).find("<svg"), std::string::npos) << f;
    EXPECT_NE(report.find(std::string("](plots/") + f + ".png)"), std::string::npos) << f;
  }
  EXPECT_TRUE(fs::exists(dir / "plots" / "scripts" / "fig11.gp"));  // re-runnable by hand
}

TEST_F(Fig8Synthetic, ComparisonTableAndOverlays) {
  mint::testing::SyntheticRun slow = options_;
  slow.zeta = 0.9;
  slow.seed = 2;
  // Own directories: ctest may run the tests of this suite in parallel processes.
  mint::testing::write_synthetic_run(kOut / "cmp_fast", pattern_, options_);
  mint::testing::write_synthetic_run(kOut / "cmp_slow", pattern_, slow);
  std::ostringstream log, err;
  ComparisonOptions opt;
  opt.overlay_channels = {"perp.theta_rx_deg"};
  const fs::path out = kOut / "comparison";
  ASSERT_EQ(write_comparison({{"zeta 0.5", kOut / "cmp_fast"}, {"zeta_0.9", kOut / "cmp_slow"}}, out, opt, log, err), 0)
      << err.str();
  const std::string md = read(out / "comparison.md");
  EXPECT_NE(md.find("| metric | zeta 0.5 | zeta_0.9 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| rise_time_ms.rx |"), std::string::npos);
  const std::string csv = read(out / "comparison.csv");
  EXPECT_EQ(csv.rfind("run,schema", 0), std::string::npos);  // strings are not metrics
  EXPECT_EQ(csv.rfind("run,samples,duration_s,holds,tolerance_deg.rx", 0), 0u) << csv.substr(0, 200);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);  // header + one row a run
  EXPECT_NE(csv.find("\nzeta 0.5,"), std::string::npos);
  // The slower, better damped run overshoots less.
  std::istringstream rows(md);
  std::string line;
  while (std::getline(rows, line)) {
    if (line.rfind("| overshoot_pct.rx |", 0) != 0) continue;
    double a = 0, b = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "| overshoot_pct.rx | %lf | %lf |", &a, &b), 2) << line;
    EXPECT_GT(a, 10.0);
    EXPECT_LT(b, 1.0);
  }
  if (!program_available(gnuplot_program({}))) GTEST_SKIP() << "gnuplot not installed";
  EXPECT_TRUE(is_png(out / "plots" / "overlay_error_rx.png")) << log.str();
  EXPECT_TRUE(is_png(out / "plots" / "overlay_channel_1.png")) << log.str();
}

TEST(ExperimentOutputs, WithoutGnuplotTheRunStillGetsMetricsAndAReport) {
  const fs::path dir = kOut / "no_gnuplot";
  mint::testing::write_synthetic_run(dir, {{0, 0, 0, 5, 0}, {0, 1, 1, 5, 0}});
  PlotOptions plot;
  plot.gnuplot = "/nonexistent/bin/gnuplot";
  std::ostringstream log, err;
  ASSERT_EQ(write_experiment_outputs(dir, ExperimentColumns{}, Tolerances{}, plot, log, err), 0);
  EXPECT_NE(err.str().find("apt-get install gnuplot-nox"), std::string::npos) << err.str();
  EXPECT_TRUE(fs::exists(dir / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "fig9.dat"));
  EXPECT_FALSE(fs::exists(dir / "plots" / "fig9_deviation.png"));
  const std::string report = read(dir / "report.md");
  EXPECT_NE(report.find("gnuplot-nox"), std::string::npos);
  EXPECT_NE(report.find("_Not drawn"), std::string::npos);
}

TEST(ExperimentOutputs, MissingRunCsvIsAnErrorMissingColumnsAreNotes) {
  std::ostringstream log, err;
  const fs::path empty = kOut / "empty_dir";
  fs::create_directories(empty);
  fs::remove(empty / "run.csv");
  EXPECT_EQ(write_experiment_outputs(empty, ExperimentColumns{}, Tolerances{}, PlotOptions{}, log, err), 1);
  EXPECT_NE(err.str().find("run.csv does not exist"), std::string::npos);

  const fs::path sparse = kOut / "sparse";
  fs::create_directories(sparse);
  std::ofstream(sparse / "run.csv") << "time_s,robot.plane_c_deg\n0,0\n0.012,0\n0.024,1\n";
  fs::remove(sparse / "summary.json");
  std::ostringstream log2, err2;
  ASSERT_EQ(write_experiment_outputs(sparse, ExperimentColumns{}, Tolerances{}, PlotOptions{}, log2, err2), 0)
      << err2.str();
  const std::string json = read(sparse / "metrics.json");
  EXPECT_NE(json.find("\"robot.module_c_deg\""), std::string::npos);  // listed as missing
  EXPECT_NE(json.find("\"rise_time_ms\": {\n    \"rx\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"overruns\": null"), std::string::npos);
  EXPECT_NE(json.find("\"cycles\": 3"), std::string::npos);  // counted from the rows
  EXPECT_NE(err2.str().find("column 'robot.module_c_deg' not in run.csv"), std::string::npos);

  std::ofstream(sparse / "run.csv") << "time_s,a\n0,zz\n";
  std::ostringstream log3, err3;
  EXPECT_EQ(write_experiment_outputs(sparse, ExperimentColumns{}, Tolerances{}, PlotOptions{}, log3, err3), 1);
  EXPECT_NE(err3.str().find("run.csv:2:3: column 'a': expected a number, got 'zz'"), std::string::npos) << err3.str();
}
