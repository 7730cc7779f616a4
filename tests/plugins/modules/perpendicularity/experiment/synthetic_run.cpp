#include "synthetic_run.hpp"

#include <cmath>
#include <fstream>
#include <random>

namespace mint::testing {
namespace {

// Second-order follower x'' = wn^2 (ref - x) - 2 zeta wn x', integrated with small substeps.
struct Follower {
  double x = 0.0, v = 0.0;
  void advance(double ref, double dt, double zeta, double wn) {
    constexpr int kSub = 24;
    const double h = dt / kSub;
    for (int i = 0; i < kSub; ++i) {
      const double a = wn * wn * (ref - x) - 2.0 * zeta * wn * v;
      v += a * h;  // semi-implicit Euler: stable for these step sizes
      x += v * h;
    }
  }
};

}  // namespace

void write_synthetic_run(const std::filesystem::path& dir, const std::vector<experiment::PatternSegment>& pattern,
                         const SyntheticRun& o) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "run.csv");
  csv.precision(10);
  csv << "time_s,tick,cycle_us,robot.plane_a_deg,robot.plane_b_deg,robot.plane_c_deg,"
         "robot.module_a_deg,robot.module_b_deg,robot.module_c_deg,"
         "perp.plane_rx_true_deg,perp.plane_ry_true_deg,"
         "perp.raw.theta_rx_deg,perp.raw.theta_ry_deg,perp.theta_rx_deg,perp.theta_ry_deg\n";
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> noise(0.0, o.noise_raw_deg);
  std::uniform_real_distribution<double> jitter(0.0, 20.0);
  Follower rx, ry;
  double ref_rx = 0.0, ref_ry = 0.0, filt_rx = 0.0, filt_ry = 0.0;
  double seg_end = 0.0;
  std::size_t seg = 0, tick = 0;
  double total = 0.0;
  for (const auto& s : pattern) total += s.hold_s + s.transition_s;
  for (double t = 0.0; t < total - 1e-9; t = static_cast<double>(++tick) * o.dt_s) {
    while (seg < pattern.size() && t >= seg_end + pattern[seg].hold_s + pattern[seg].transition_s - 1e-9) {
      seg_end += pattern[seg].hold_s + pattern[seg].transition_s;
      ++seg;
    }
    const auto& p = pattern[std::min(seg, pattern.size() - 1)];
    const double tgt_rx = p.c_deg, tgt_ry = p.b_deg;
    // The dead zone: correct only when the module is outside the band.
    if (std::abs(tgt_rx - rx.x) > o.tol_rx_deg) ref_rx = tgt_rx;
    if (std::abs(tgt_ry - ry.x) > o.tol_ry_deg) ref_ry = tgt_ry;
    rx.advance(ref_rx, o.dt_s, o.zeta, o.wn_rad_s);
    ry.advance(ref_ry, o.dt_s, o.zeta, o.wn_rad_s);
    const double dev_rx = tgt_rx - rx.x, dev_ry = tgt_ry - ry.x;
    const double raw_rx = dev_rx + noise(rng), raw_ry = dev_ry + noise(rng);
    filt_rx += o.filter_alpha * (raw_rx - filt_rx);
    filt_ry += o.filter_alpha * (raw_ry - filt_ry);
    csv << t << ',' << tick << ',' << 40.0 + jitter(rng) << ',' << p.a_deg << ',' << tgt_ry << ',' << tgt_rx << ",0,"
        << ry.x << ',' << rx.x << ',' << dev_rx << ',' << dev_ry << ',' << raw_rx << ',' << raw_ry << ',' << filt_rx
        << ',' << filt_ry << '\n';
  }
  std::ofstream(dir / "summary.json") << "{\n  \"cycles\": " << tick
                                      << ",\n  \"overruns\": 0,\n  \"wall_time_s\": 1.25\n}\n";
}

}  // namespace mint::testing
