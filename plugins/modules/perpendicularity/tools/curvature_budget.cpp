#include "curvature_budget.hpp"

#include "principle_error.hpp"

#include <mint/experiment/plots.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

namespace mint::perp_tools {

namespace {

using perpendicularity::PrincipleError;
using perpendicularity::SkinKind;

constexpr SkinKind kSkins[] = {SkinKind::cylinder_x, SkinKind::cylinder_y, SkinKind::sphere};
constexpr double kSweepRadii[] = {500, 1000, 1500, 2000, 3000, 5000};

struct Setup {
  std::vector<sdk::Beam> beams;
  sdk::Vec3 drill = sdk::Vec3::Zero();
  double standoff_mm = 0;
  double spot_radius_mm = 0;  // mean distance of the beams' origins from the drilling point
};

Setup setup_of(const PerpTools& tools) {
  Setup s;
  s.beams = tools.layout.beams();
  const sdk::Beam& s1 = s.beams.front();
  s.drill = tools.layout.drill_point_mm.value_or(sdk::Vec3(s1.origin_mm.x(), s1.origin_mm.y(), 0));
  const auto& spec = tools.specs.front();
  s.standoff_mm = s1.origin_mm.z() + 0.5 * (spec.range_near_mm + spec.range_far_mm) * s1.direction.z();
  for (const auto& b : s.beams)
    s.spot_radius_mm += std::hypot(b.origin_mm.x() - s.drill.x(), b.origin_mm.y() - s.drill.y());
  s.spot_radius_mm /= static_cast<double>(s.beams.size());
  return s;
}

// The layout scaled about the drilling point across S's x, y.
std::vector<sdk::Beam> scaled(const Setup& s, double factor) {
  auto out = s.beams;
  for (auto& b : out) {
    b.origin_mm.x() = s.drill.x() + factor * (b.origin_mm.x() - s.drill.x());
    b.origin_mm.y() = s.drill.y() + factor * (b.origin_mm.y() - s.drill.y());
  }
  return out;
}

double deg(double rad) { return sdk::rad2deg(rad); }

// The standard deviation of the estimated tilt from the sensors' repeatability, square on the
// skin: Gaussian distance errors through the estimator (any estimator, any N).
std::array<double, 2> instrument_std(sdk::Estimator& est, const Setup& s, const std::vector<double>& sigma,
                                     const perpendicularity::SkinCaster& cast, std::uint64_t samples,
                                     std::uint64_t seed) {
  const sdk::Vec3 skin_origin(s.drill.x(), s.drill.y(), s.standoff_mm);
  std::vector<double> d0;
  for (const auto& b : s.beams) d0.push_back(cast(sdk::Beam{b.origin_mm - skin_origin, b.direction}));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  double sx = 0, sxx = 0, sy = 0, syy = 0, n = 0;
  std::vector<double> d(d0.size());
  for (std::uint64_t k = 0; k < samples; ++k) {
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = d0[i] + sigma[i] * unit(rng);
    sdk::PlaneEstimate e;
    if (sdk::failed(est.estimate(d, e)) || !e.valid) continue;
    sx += e.theta_rx_rad, sxx += e.theta_rx_rad * e.theta_rx_rad;
    sy += e.theta_ry_rad, syy += e.theta_ry_rad * e.theta_ry_rad;
    n += 1;
  }
  if (n < 2) return {sdk::kNaN, sdk::kNaN};
  return {std::sqrt(std::max(0.0, sxx / n - (sx / n) * (sx / n))),
          std::sqrt(std::max(0.0, syy / n - (sy / n) * (sy / n)))};
}

// The world of the configuration, when it offers a simulated part.
struct ConfiguredPart {
  sdk::Owned<sdk::World> world{nullptr, sdk::PluginDeleter{}};
  const sdk::SimWorld* sim = nullptr;
};
ConfiguredPart configured_part(PerpTools& tools) {
  ConfiguredPart p;
  if (!tools.config.world) return p;
  const auto& w = *tools.config.world;
  p.world = tools.host.create<sdk::World>(w.plugin, w.instance, w.params);
  p.sim = tools.host.services().find<sdk::SimWorld>();
  return p;
}

void print_principle(std::ostream& out, const std::string& what, const PrincipleError& e) {
  if (!e.ok) {
    fmt::print(out, "  {:<44} {}\n", what, e.why);
    return;
  }
  fmt::print(out, "  {:<44} rx {:9.5f}  ry {:9.5f}  angle {:9.5f} deg\n", what, deg(e.rx_rad), deg(e.ry_rad),
             deg(e.angle_rad()));
}

struct SweepRow {
  double radius_mm, best_spot_mm, principle_deg, instrument_deg;
};

void write_sweep(const std::filesystem::path& dir, const std::vector<double>& spots,
                 const std::vector<std::vector<double>>& sums, const std::vector<SweepRow>& rows, std::ostream& out) {
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "spot_radius.csv");
    csv << "spot_radius_mm";
    for (const double R : kSweepRadii) csv << ",sum_deg_R" << R;
    csv << "\n";
    for (std::size_t i = 0; i < spots.size(); ++i) {
      csv << fmt::format("{}", spots[i]);
      for (const auto& s : sums) csv << fmt::format(",{:.9g}", s[i]);
      csv << "\n";
    }
  }
  {
    std::ofstream best(dir / "spot_radius_best.csv");
    best << "radius_mm,best_spot_radius_mm,principle_deg,instrument_deg,sum_deg\n";
    for (const auto& r : rows)
      best << fmt::format("{},{},{:.9g},{:.9g},{:.9g}\n", r.radius_mm, r.best_spot_mm, r.principle_deg,
                          r.instrument_deg, r.principle_deg + r.instrument_deg);
  }
  const std::filesystem::path script = dir / "spot_radius.gp";
  {
    std::ofstream gp(script);
    gp << "# principle + instrument error against the spot radius (mint budget); run: gnuplot spot_radius.gp\n"
          "set datafile separator ','\nset key top right\nset logscale y\nset grid\n"
          "set xlabel 'spot radius (mm, the layout scaled about the drilling point)'\n"
          "set ylabel 'principle + instrument error (deg)'\n";
    for (const char* term : {"pngcairo size 900,560", "svg size 900,560"}) {
      const bool png = std::string(term).starts_with("png");
      gp << "set terminal " << term << "\nset output '" << (png ? "spot_radius.png" : "spot_radius.svg") << "'\n";
      gp << "plot ";
      for (std::size_t k = 0; k < std::size(kSweepRadii); ++k)
        gp << (k ? ", " : "") << "'spot_radius.csv' using 1:" << k + 2 << " with lines lw 2 title 'R " << kSweepRadii[k]
           << " mm'";
      gp << "\n";
    }
  }
  if (experiment::run_script_in_folder(dir, "spot_radius.gp", out))
    fmt::print(out, "wrote {0}/spot_radius.png, {0}/spot_radius.svg, {0}/spot_radius.csv, {0}/spot_radius_best.csv\n",
               dir.string());
}

}  // namespace

bool curvature_budget(PerpTools& tools, const CurvatureBudgetOptions& o, std::ostream& out) {
  const Setup s = setup_of(tools);
  std::vector<double> sigma;
  for (const auto& spec : tools.specs) sigma.push_back(spec.noise_std_mm);
  auto est = tools.make_estimator("");
  const std::string estimator = tools.module->params.child("estimator").string("plugin");
  fmt::print(out,
             "\ncurved skins: {} with {} sensors, tool axis through the drilling point ({}, {}) mm, spot "
             "radius {:.2f} mm (the beams' mean distance from it), stand-off {:.1f} mm\n",
             estimator, s.beams.size(), s.drill.x(), s.drill.y(), s.spot_radius_mm, s.standoff_mm);
  fmt::print(out, "principle error (the tilt read with perfect sensors, the tool square to the skin):\n");
  const auto part = configured_part(tools);
  if (part.sim) {
    const auto caster = [sim = part.sim](const sdk::Beam& b) { return sim->cast_in_target_mm(b); };
    print_principle(out, "configured part (world " + tools.config.world->plugin + ")",
                    perpendicularity::principle_error(*est, s.beams, s.drill, s.standoff_mm, caster));
  }
  if (o.radius_mm)
    for (const SkinKind k : kSkins)
      print_principle(out, fmt::format("--radius {}: {}", *o.radius_mm, perpendicularity::to_string(k)),
                      perpendicularity::principle_error(*est, s.beams, s.drill, s.standoff_mm,
                                                        perpendicularity::closed_form_skin(k, *o.radius_mm)));
  if (!part.sim && !o.radius_mm) fmt::print(out, "  (no simulated part: give --radius R for the part's radius)\n");
  // The instrument error on the plane (its first order is the same on a skin).
  const auto plane = [](const sdk::Beam& b) { return -b.origin_mm.z() / b.direction.normalized().z(); };
  const auto inst = instrument_std(*est, s, sigma, plane, o.samples, o.seed);
  fmt::print(out,
             "instrument error (the sensors' repeatability through {}, Monte Carlo, {} samples, seed {}): "
             "std rx {:.5f}  ry {:.5f} deg\n",
             estimator, o.samples, o.seed, deg(inst[0]), deg(inst[1]));
  if (!(s.spot_radius_mm > 0.0)) return true;
  // The sweep: the layout scaled about the drilling point; instrument error ~ 1 / spot radius.
  std::vector<double> spots;
  for (double r = 5.0; r <= 150.0 + 1e-9; r += 2.5) spots.push_back(r);
  std::vector<std::vector<double>> sums;
  std::vector<SweepRow> rows;
  const double inst0 = deg(std::max(inst[0], inst[1]));
  for (const double R : kSweepRadii) {
    std::vector<double> sum;
    SweepRow best{R, 0, 0, 0};
    double best_sum = std::numeric_limits<double>::infinity();
    for (const double r : spots) {
      const double f = r / s.spot_radius_mm;
      const auto beams = scaled(s, f);
      std::string why;
      double principle = 0;
      if (sdk::failed(est->set_geometry(beams, &why))) principle = sdk::kNaN;
      for (const SkinKind k : kSkins) {
        const auto e = perpendicularity::principle_error(*est, beams, s.drill, s.standoff_mm,
                                                         perpendicularity::closed_form_skin(k, R));
        principle = std::max(principle, e.ok ? deg(e.angle_rad()) : sdk::kNaN);
      }
      const double instrument = inst0 / f;
      sum.push_back(principle + instrument);
      if (principle + instrument < best_sum) {
        best_sum = principle + instrument;
        best = {R, r, principle, instrument};
      }
    }
    sums.push_back(std::move(sum));
    rows.push_back(best);
  }
  est->set_geometry(s.beams);
  fmt::print(out,
             "spot radius that minimises principle (the worst of a cylinder along x, along y and a sphere) + "
             "instrument (1 std) error, this layout scaled about the drilling point, 5 to 150 mm:\n");
  fmt::print(out, "  {:>8}  {:>16}  {:>14}  {:>15}  {:>10}\n", "R mm", "best spot r mm", "principle deg",
             "instrument deg", "sum deg");
  for (const auto& r : rows)
    fmt::print(out, "  {:>8}  {:>16}  {:>14.5f}  {:>15.5f}  {:>10.5f}{}\n", r.radius_mm, r.best_spot_mm,
               r.principle_deg, r.instrument_deg, r.principle_deg + r.instrument_deg,
               r.best_spot_mm >= spots.back() ? "  (the largest tried: no principle error to speak of)" : "");
  if (!o.out_dir.empty()) write_sweep(o.out_dir, spots, sums, rows, out);
  return true;
}

}  // namespace mint::perp_tools
