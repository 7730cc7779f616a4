// gnuplot is run as a separate program (posix_spawn, no shell) on data files the C++ side
// prepares, so the figures need nothing from gnuplot but its standard terminals.
#include <mint/experiment/plots.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

extern char** environ;

namespace mint::experiment {
namespace fs = std::filesystem;
namespace {

bool has_finite(const std::vector<double>* v) {
  if (!v) return false;
  return std::any_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); });
}

void write_value(std::ostream& out, double v) {
  if (std::isfinite(v)) out << v;
  else out << "NaN";
}

// Writes every script next to the plots (so `gnuplot -e ... fig9.gp` can be re-run by hand).
fs::path install_scripts(const fs::path& plot_dir) {
  fs::path dir = plot_dir / "scripts";  // not const: returned by move
  fs::create_directories(dir);
  for (const char* name :
       {"common.gp", "fig9.gp", "fig10.gp", "fig11.gp", "overlay.gp", "intervals.gp", "convergence.gp"}) {
    std::ofstream(dir / name, std::ios::binary) << embedded_script(name);
  }
  return dir;
}

// Renders one figure in every requested format; records written files or failures.
void render(const std::string& program, const fs::path& scripts, const std::string& script,
            const std::string& assignments, const fs::path& plot_dir, const PlotOptions& options, Figure& figure,
            PlotResult& result) {
  std::vector<std::string> formats;
  if (options.png) formats.push_back("png");
  if (options.svg) formats.push_back("svg");
  for (const auto& fmt : formats) {
    const fs::path out = plot_dir / (figure.name + "." + fmt);
    std::error_code ec;
    fs::remove(out, ec);
    const std::string vars = assignments + "; fmt=" + gnuplot_quote(fmt) + "; out=" + gnuplot_quote(out.string()) +
                             "; scripts=" + gnuplot_quote(scripts.string());
    const int status = run_gnuplot(program, vars, scripts / script, plot_dir / "gnuplot.log");
    if (status == 0 && fs::exists(out) && fs::file_size(out) > 0) {
      figure.files.push_back(out);
    } else {
      result.messages.push_back("gnuplot failed on " + script + " (" + fmt + ", status " + std::to_string(status) +
                                "); see " + (plot_dir / "gnuplot.log").string());
    }
  }
}

std::string flag(bool b) { return b ? "1" : "0"; }

}  // namespace

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += "''";  // gnuplot's escape inside single quotes
    else out += c;
  }
  return out + "'";
}

std::string gnuplot_program(const PlotOptions& options) {
  if (!options.gnuplot.empty()) return options.gnuplot;
  if (const char* env = std::getenv("MINT_GNUPLOT"); env && *env) return env;
  return "gnuplot";
}

bool program_available(const std::string& program) {
  if (program.empty()) return false;
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

int run_gnuplot(const std::string& program, const std::string& assignments, const fs::path& script,
                const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log_name = log.string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_name.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::string arg0 = program, arg1 = "-e", arg2 = assignments, arg3 = script.string();
  char* argv[] = {arg0.data(), arg1.data(), arg2.data(), arg3.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool run_script_in_folder(const fs::path& dir, const std::string& script_name, std::ostream& messages) {
  const std::string program = gnuplot_program({});
  if (!program_available(program)) {
    messages << kGnuplotInstallHint << "\n";
    return false;
  }
  // Absolute: gnuplot opens the script after its -e commands, the cd among them.
  const fs::path folder = fs::absolute(dir);
  const fs::path log = folder / (fs::path(script_name).stem().string() + ".log");
  const int rc = run_gnuplot(program, "cd " + gnuplot_quote(folder.string()), folder / script_name, log);
  if (rc == 0) {
    std::error_code ec;
    fs::remove(log, ec);
    return true;
  }
  messages << "gnuplot failed (" << rc << "): see " << log.string() << "\n";
  return false;
}

void write_plot_data(const fs::path& file, const std::vector<double>& t,
                     const std::vector<const std::vector<double>*>& series, std::size_t max_points) {
  std::ofstream out(file);
  out.precision(9);
  out << "# time_s";
  for (std::size_t i = 0; i < series.size(); ++i) out << " c" << (i + 2);
  out << "\n";
  const std::size_t n = t.size();
  auto value = [&](std::size_t s, std::size_t k) { return series[s] ? (*series[s])[k] : std::nan(""); };
  if (max_points < 4 || n <= max_points) {
    for (std::size_t k = 0; k < n; ++k) {
      write_value(out, t[k]);
      for (std::size_t s = 0; s < series.size(); ++s) out << ' ', write_value(out, value(s, k));
      out << "\n";
    }
    return;
  }
  const std::size_t buckets = max_points / 2;
  std::vector<double> lo(series.size()), hi(series.size());
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * n / buckets, last = (b + 1) * n / buckets;
    if (first >= last) continue;
    std::fill(lo.begin(), lo.end(), std::nan(""));
    std::fill(hi.begin(), hi.end(), std::nan(""));
    for (std::size_t s = 0; s < series.size(); ++s) {
      for (std::size_t k = first; k < last; ++k) {
        const double v = value(s, k);
        if (!std::isfinite(v)) continue;
        if (!std::isfinite(lo[s]) || v < lo[s]) lo[s] = v;
        if (!std::isfinite(hi[s]) || v > hi[s]) hi[s] = v;
      }
    }
    const double tm = 0.5 * (t[first] + t[last - 1]);
    for (const auto* row : {&lo, &hi}) {
      write_value(out, tm);
      for (const double v : *row) out << ' ', write_value(out, v);
      out << "\n";
    }
  }
}

PlotResult plot_run(const sdk::CsvColumns& run, const ExperimentColumns& columns, const Tolerances& tolerances,
                    const fs::path& plot_dir, const PlotOptions& options) {
  PlotResult result;
  const std::string program = gnuplot_program(options);
  result.gnuplot_found = program_available(program);
  fs::create_directories(plot_dir);
  const auto& t = run.column(columns.time);

  // Fig. 9: estimated deviation, raw and filtered.
  const auto* rx_raw = run.find(columns.rx.estimate_raw);
  const auto* rx_filt = run.find(columns.rx.estimate_filtered);
  const auto* ry_raw = run.find(columns.ry.estimate_raw);
  const auto* ry_filt = run.find(columns.ry.estimate_filtered);
  const bool has_raw = has_finite(rx_raw) || has_finite(ry_raw);
  const bool has_filt = has_finite(rx_filt) || has_finite(ry_filt);

  // Fig. 10: orientations in BASE.
  auto all_of = [&](const std::array<std::string, 3>& names) {
    return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return has_finite(run.find(n)); });
  };
  const bool has_plane = all_of(columns.plane_abc), has_module = all_of(columns.module_abc);

  // Fig. 11: differences.
  const Series d_rx =
      difference(series_of(run, columns.time, columns.rx.target), series_of(run, columns.time, columns.rx.response));
  const Series d_ry =
      difference(series_of(run, columns.time, columns.ry.target), series_of(run, columns.time, columns.ry.response));
  const auto* e_rx = run.find(columns.rx.error);
  const auto* e_ry = run.find(columns.ry.error);
  const bool has_diff = has_finite(&d_rx.y) || has_finite(&d_ry.y);
  const bool has_error = has_finite(e_rx) || has_finite(e_ry);

  struct Job {
    Figure figure;
    std::string script, assignments;
  };
  std::vector<Job> jobs;
  const std::string title = "run_title=''";
  if (has_raw || has_filt) {
    write_plot_data(plot_dir / "fig9.dat", t, {rx_raw, rx_filt, ry_raw, ry_filt}, options.max_points);
    jobs.push_back({{"fig9_deviation", "Angular deviation in the module frame, raw and filtered (paper Fig. 9)", {}},
                    "fig9.gp",
                    "data=" + gnuplot_quote((plot_dir / "fig9.dat").string()) + "; has_raw=" + flag(has_raw) +
                        "; has_filtered=" + flag(has_filt) + "; " + title});
  } else {
    result.messages.push_back("Fig. 9 skipped: no estimate columns (" + columns.rx.estimate_raw + ", " +
                              columns.rx.estimate_filtered + ", ...)");
  }
  if (has_plane || has_module) {
    std::vector<const std::vector<double>*> cols;
    for (const auto& n : columns.plane_abc) cols.push_back(run.find(n));
    for (const auto& n : columns.module_abc) cols.push_back(run.find(n));
    write_plot_data(plot_dir / "fig10.dat", t, cols, options.max_points);
    jobs.push_back({{"fig10_orientation",
                     "Orientation of the target plane and of the module in BASE, KUKA A, B, C (paper Fig. 10)",
                     {}},
                    "fig10.gp",
                    "data=" + gnuplot_quote((plot_dir / "fig10.dat").string()) + "; has_plane=" + flag(has_plane) +
                        "; has_module=" + flag(has_module) + "; " + title});
  } else {
    result.messages.push_back("Fig. 10 skipped: no complete A, B, C columns for the plane or the module");
  }
  if (has_diff || has_error) {
    write_plot_data(plot_dir / "fig11.dat", t, {&d_rx.y, &d_ry.y, e_rx, e_ry}, options.max_points);
    char tol[96];
    std::snprintf(tol, sizeof tol, "tol_rx=%.17g; tol_ry=%.17g", tolerances.rx_deg, tolerances.ry_deg);
    jobs.push_back({{"fig11_difference", "Plane minus module orientation with the tolerance bands (paper Fig. 11)", {}},
                    "fig11.gp",
                    "data=" + gnuplot_quote((plot_dir / "fig11.dat").string()) + "; " + tol +
                        "; has_diff=" + flag(has_diff) + "; has_error=" + flag(has_error) + "; " + title});
  } else {
    result.messages.push_back("Fig. 11 skipped: no target/response or error columns");
  }

  if (!result.gnuplot_found) {
    result.messages.push_back(std::string(kGnuplotInstallHint) + " [looked for '" + program + "']");
    for (auto& j : jobs) result.figures.push_back(j.figure);  // data files are there, images not
    return result;
  }
  const fs::path scripts = install_scripts(plot_dir);
  for (auto& j : jobs) {
    render(program, scripts, j.script, j.assignments, plot_dir, options, j.figure, result);
    result.figures.push_back(j.figure);
  }
  return result;
}

PlotResult plot_overlay(const std::vector<std::string>& run_names, const std::vector<Series>& series,
                        const std::string& channel_label, const std::string& figure_name, const fs::path& plot_dir,
                        const PlotOptions& options) {
  PlotResult result;
  const std::string program = gnuplot_program(options);
  result.gnuplot_found = program_available(program);
  fs::create_directories(plot_dir);
  std::string names;
  for (std::size_t i = 0; i < series.size(); ++i) {
    write_plot_data(plot_dir / (figure_name + "_" + std::to_string(i + 1) + ".dat"), series[i].t, {&series[i].y},
                    options.max_points);
    std::string n = i < run_names.size() ? run_names[i] : "run" + std::to_string(i + 1);
    std::replace(n.begin(), n.end(), ' ', '_');  // word() splits at blanks
    names += (names.empty() ? "" : " ") + n;
  }
  Figure figure{figure_name, channel_label + " across runs", {}};
  if (!result.gnuplot_found) {
    result.messages.push_back(std::string(kGnuplotInstallHint) + " [looked for '" + program + "']");
    result.figures.push_back(figure);
    return result;
  }
  const fs::path scripts = install_scripts(plot_dir);
  const std::string vars = "prefix=" + gnuplot_quote((plot_dir / figure_name).string()) +
                           "; n=" + std::to_string(series.size()) + "; names=" + gnuplot_quote(names) +
                           "; ylab=" + gnuplot_quote(channel_label) + "; run_title=''";
  render(program, scripts, "overlay.gp", vars, plot_dir, options, figure, result);
  result.figures.push_back(figure);
  return result;
}

namespace {
// A variant's name under its column: whole up to 34 characters, else its head and tail around
// "..." (--label gives short names).
std::string tick_label(const std::string& name) {
  constexpr std::size_t kMax = 34;
  if (name.size() <= kMax) return name;
  return name.substr(0, 16) + "..." + name.substr(name.size() - 15);
}
}  // namespace

std::pair<double, double> interval_y_range(const std::vector<IntervalRow>& rows, bool non_negative) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (const auto& r : rows) {
    take(r.mean);
    take(r.low);
    take(r.high);
    for (const double v : r.values) take(v);
  }
  if (!(lo <= hi)) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double pad = hi > lo ? 0.08 * (hi - lo) : (hi != 0.0 ? 0.01 * std::abs(hi) : 1.0);
  lo -= pad;
  hi += pad;
  if (non_negative) lo = std::max(lo, 0.0);
  return {lo, hi};
}

PlotResult plot_intervals(const std::vector<IntervalRow>& rows, const std::string& label, const std::string& title,
                          const std::string& figure_name, const fs::path& plot_dir, const PlotOptions& options,
                          const IntervalStyle& style) {
  PlotResult result;
  const std::string program = gnuplot_program(options);
  result.gnuplot_found = program_available(program);
  fs::create_directories(plot_dir);
  const fs::path data = plot_dir / (figure_name + ".dat"), points = plot_dir / (figure_name + "_seeds.dat");
  std::size_t longest_name = 1;
  {
    std::ofstream d(data), p(points);
    p.precision(17);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      d << i + 1 << ' ';
      write_value(d, rows[i].mean);
      d << ' ';
      write_value(d, std::isfinite(rows[i].low) ? rows[i].low : rows[i].mean);
      d << ' ';
      write_value(d, std::isfinite(rows[i].high) ? rows[i].high : rows[i].mean);
      std::string n = tick_label(rows[i].name);
      std::replace(n.begin(), n.end(), '"', '\'');
      longest_name = std::max(longest_name, n.size());
      d << " \"" << n << "\"\n";
      // Each seed a little to the side of the next (spread over 0.4 of the slot), so equal values
      // do not hide each other.
      const std::size_t m = rows[i].values.size();
      for (std::size_t j = 0; j < m; ++j) {
        const double v = rows[i].values[j];
        if (!std::isfinite(v)) continue;
        const double dx = m > 1 ? 0.4 * (static_cast<double>(j) / static_cast<double>(m - 1) - 0.5) : 0.0;
        p << static_cast<double>(i + 1) + dx << ' ' << v << '\n';
      }
    }
  }
  Figure figure{figure_name, label + ": mean and " + style.interval + " over seeds, each variant", {}};
  if (!result.gnuplot_found) {
    result.messages.push_back(std::string(kGnuplotInstallHint) + " [looked for '" + program + "']");
    result.figures.push_back(figure);
    return result;
  }
  const fs::path scripts = install_scripts(plot_dir);
  const auto [ylo, yhi] = interval_y_range(rows, style.non_negative);
  // Room under the axis for the longest name, written upwards (a character is about half a line).
  const double bmargin = std::clamp(2.0 + 0.5 * static_cast<double>(longest_name), 4.0, 20.0);
  std::string vars = "data=" + gnuplot_quote(data.string()) + "; points=" + gnuplot_quote(points.string()) +
                     "; n=" + std::to_string(rows.size()) + "; ylab=" + gnuplot_quote(label) +
                     "; run_title=" + gnuplot_quote(title) + "; ci_label=" + gnuplot_quote("mean, " + style.interval) +
                     "; bmargin=" + std::to_string(bmargin);
  if (std::isfinite(ylo) && std::isfinite(yhi)) {
    char range[96];
    std::snprintf(range, sizeof range, "; ylo=%.17g; yhi=%.17g", ylo, yhi);
    vars += range;
  }
  render(program, scripts, "intervals.gp", vars, plot_dir, options, figure, result);
  result.figures.push_back(figure);
  return result;
}

PlotResult plot_convergence(const std::vector<ConvergencePoint>& evaluations, const std::string& title,
                            const std::string& figure_name, const fs::path& plot_dir, const PlotOptions& options) {
  PlotResult result;
  const std::string program = gnuplot_program(options);
  result.gnuplot_found = program_available(program);
  fs::create_directories(plot_dir);
  const fs::path data = plot_dir / (figure_name + ".dat");
  bool positive = !evaluations.empty();
  {
    std::ofstream d(data);
    std::size_t best = evaluations.size();
    for (std::size_t i = 0; i < evaluations.size(); ++i) {
      const auto& e = evaluations[i];
      if (std::isfinite(e.value) && (best == evaluations.size() || (e.feasible && !evaluations[best].feasible) ||
                                     (e.feasible == evaluations[best].feasible && e.value < evaluations[best].value)))
        best = i;
      positive = positive && (!std::isfinite(e.value) || e.value > 0.0);
      d << i + 1 << ' ';
      write_value(d, e.value);
      d << ' ' << (e.feasible ? 1 : 0) << ' ';
      write_value(d, best < evaluations.size() ? evaluations[best].value : kNaN);
      d << '\n';
    }
  }
  Figure figure{figure_name, "objective value of each evaluation and the best so far", {}};
  if (!result.gnuplot_found) {
    result.messages.push_back(std::string(kGnuplotInstallHint) + " [looked for '" + program + "']");
    result.figures.push_back(figure);
    return result;
  }
  const fs::path scripts = install_scripts(plot_dir);
  const std::string vars =
      "data=" + gnuplot_quote(data.string()) + "; run_title=" + gnuplot_quote(title) + "; logy=" + flag(positive);
  render(program, scripts, "convergence.gp", vars, plot_dir, options, figure, result);
  result.figures.push_back(figure);
  return result;
}

}  // namespace mint::experiment
