#include <mint/experiment/report.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace mint::experiment {
namespace fs = std::filesystem;
namespace {

std::string num(double v, int precision = 3) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

std::string opt(const std::optional<double>& v, int precision = 0) { return v ? num(*v, precision) : "n/a"; }

std::string row(const std::string& metric, const std::string& rx, const std::string& ry, const std::string& paper) {
  return "| " + metric + " | " + rx + " | " + ry + " | " + paper + " |\n";
}

}  // namespace

std::string render_report(const RunMetrics& m, const PlotResult& plots, const fs::path& run_dir,
                          const ExperimentColumns& columns, const Tolerances& tol) {
  std::ostringstream out;
  out << "# Run report: " << run_dir.filename().string() << "\n\n";
  out << "Perpendicularity experiment of the paper (COBEM-2017-0994, Sec. 4, Fig. 8 to 11) "
         "computed from `run.csv` of this directory. Definitions: docs/metrics.md. "
         "θRx: rotation about the module's x axis (S1–S3 pair), θRy: about its y axis (S1–S2 pair).\n\n";
  out << "- samples: " << m.samples << ", duration: " << num(m.duration_s, 1) << " s, holds: " << m.holds
      << ", steps: " << m.rx.steps << " (θRx), " << m.ry.steps << " (θRy)\n";
  out << "- cycles: " << opt(m.summary.cycles) << ", overruns: " << opt(m.summary.overruns)
      << ", wall time: " << opt(m.summary.wall_time_s, 2) << " s";
  if (std::isfinite(m.cycle_us_p50))
    out << ", cycle time p50/p99/max: " << num(m.cycle_us_p50, 1) << " / " << num(m.cycle_us_p99, 1) << " / "
        << num(m.cycle_us_max, 1) << " µs";
  out << "\n- tracking error from: θRx `" << m.rx.error_source << "`, θRy `" << m.ry.error_source << "`\n\n";

  out << "## This run beside the paper\n\n";
  out << "| metric | θRx | θRy | paper |\n|---|---|---|---|\n";
  out << row("tolerance band (°)", num(tol.rx_deg, 2), num(tol.ry_deg, 2), "0.5 θRx, 1.5 θRy");
  out << row("noise, raw estimate: std in steady state (°)", num(m.rx.noise_raw_std_deg), num(m.ry.noise_raw_std_deg),
             "1.2 (\"variance\", Fig. 9, black)");
  out << row("noise, filtered estimate: std in steady state (°)", num(m.rx.noise_filtered_std_deg),
             num(m.ry.noise_filtered_std_deg), "0.20 (Kalman, Fig. 9, blue)");
  out << row("rise time 10→90 %, median (ms)", num(m.rx.rise_time_ms_median, 0), num(m.ry.rise_time_ms_median, 0),
             "280 (Fig. 10)");
  out << row("steps with a rise / steps", std::to_string(m.rx.risen) + " / " + std::to_string(m.rx.steps),
             std::to_string(m.ry.risen) + " / " + std::to_string(m.ry.steps), "every step converged");
  out << row(
      "overshoot, median / max (% of step)", num(m.rx.overshoot_pct_median, 1) + " / " + num(m.rx.overshoot_pct_max, 1),
      num(m.ry.overshoot_pct_median, 1) + " / " + num(m.ry.overshoot_pct_max, 1), "present, not quantified (Fig. 10)");
  out << row("settling time into the band, median / max (ms)",
             num(m.rx.settling_time_ms_median, 0) + " / " + num(m.rx.settling_time_ms_max, 0),
             num(m.ry.settling_time_ms_median, 0) + " / " + num(m.ry.settling_time_ms_max, 0), "not given");
  out << row("mean error over the run, signed (°)", num(m.rx.tracking.mean, 4), num(m.ry.tracking.mean, 4),
             "−0.0171 (angle A, S1–S3) / 0.210 (angle C, S1–S2)");
  out << row("static error, last 1 s of each hold: mean abs / max abs (°)",
             num(m.rx.static_error_mean_deg) + " / " + num(m.rx.static_error_max_deg),
             num(m.ry.static_error_mean_deg) + " / " + num(m.ry.static_error_max_deg),
             "mostly within tolerance; beyond near 400 s and 500 s (Fig. 11)");
  out << row("holds inside the band (%)", num(m.rx.within_tolerance_pct, 1), num(m.ry.within_tolerance_pct, 1),
             "\"mostly\" (Fig. 11)");
  out << row("tracking error rms / max abs (°)", num(m.rx.tracking.rms) + " / " + num(m.rx.tracking.max_abs),
             num(m.ry.tracking.rms) + " / " + num(m.ry.tracking.max_abs), "dynamic errors exceed the band");
  out << "\nHolds inside the band on both axes: **" << num(m.within_tolerance_pct, 1) << " %**.\n\n";
  out << "The paper's \"variance\" of 1.2° and 0.20° is read here as the spread of the estimate in "
         "steady state and compared with its standard deviation; the paper reports its mean errors in "
         "KUKA angles A and C of its BASE frame, which it ties to the S1–S3 and S1–S2 pairs.\n\n";

  out << "## Figures\n\n";
  bool any_image = false;
  for (const auto& f : plots.figures) {
    out << "### " << f.caption << "\n\n";
    const fs::path* png = nullptr;
    const fs::path* svg = nullptr;
    for (const auto& p : f.files) {
      if (p.extension() == ".png") png = &p;
      if (p.extension() == ".svg") svg = &p;
    }
    if (png) {
      out << "![" << f.caption << "](" << fs::relative(*png, run_dir).generic_string() << ")\n\n";
      any_image = true;
    }
    if (svg)
      out << "Vector version: [" << svg->filename().string() << "](" << fs::relative(*svg, run_dir).generic_string()
          << ")\n\n";
    if (!png && !svg)
      out << "_Not drawn (see the notes below); its data are in `plots/" << f.name.substr(0, f.name.find('_'))
          << ".dat`._\n\n";
  }
  if (!any_image && plots.figures.empty()) out << "_No figure could be drawn from this run's columns._\n\n";

  if (!m.missing_columns.empty() || !plots.messages.empty() || !m.notes.empty()) {
    out << "## Notes\n\n";
    for (const auto& c : m.missing_columns) out << "- column `" << c << "` is not in run.csv\n";
    for (const auto& n : m.notes) out << "- " << n << "\n";
    for (const auto& n : plots.messages) out << "- " << n << "\n";
    out << "\n";
  }
  out << "Columns used: time `" << columns.time << "`; θRx target/response `" << columns.rx.target << "` / `"
      << columns.rx.response << "`; θRy target/response `" << columns.ry.target << "` / `" << columns.ry.response
      << "`.\n";
  return out.str();
}

}  // namespace mint::experiment
