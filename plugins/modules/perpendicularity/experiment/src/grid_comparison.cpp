#include <mint/experiment/grid.hpp>
#include <mint/experiment/grid_comparison.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <set>

namespace mint::experiment {
namespace fs = std::filesystem;
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
bool starts_with(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
std::string full(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
// 17 significant digits: a double read back bit for bit (runs.csv, the data behind every figure).
std::string exact(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string pvalue(double p) {
  if (!std::isfinite(p)) return "n/a";
  if (p < 1e-4) return "< 0.0001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", p);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const double* lookup(const FlatMetrics& m, const std::string& key) {
  for (const auto& [k, v] : m)
    if (k == key) return &v;
  return nullptr;
}

std::vector<std::uint64_t> common_seeds(const VariantRuns& a, const VariantRuns& b) {
  std::vector<std::uint64_t> out;
  for (const auto s : a.seeds)
    if (std::find(b.seeds.begin(), b.seeds.end(), s) != b.seeds.end()) out.push_back(s);
  return out;
}

std::vector<std::string> all_keys(const std::vector<VariantRuns>& variants) {
  std::vector<std::string> keys;
  for (const auto& v : variants)
    for (const auto& r : v.runs)
      for (const auto& kv : r)
        if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  return keys;
}

std::string label_of(const std::string& key) {
  const MetricInfo i = metric_info(key);
  return i.unit.empty() ? key : key + " (" + i.unit + ")";
}

}  // namespace

const char* to_string(Better b) noexcept {
  switch (b) {
    case Better::lower: return "lower";
    case Better::higher: return "higher";
    case Better::closer_to_zero: return "closer to 0";
    case Better::none: return "";
  }
  return "";
}

MetricInfo metric_info(const std::string& key) {
  MetricInfo i;
  const std::string head = key.substr(0, key.find('.'));
  if (ends_with(head, "_ms") || ends_with(head, "_ms_max")) i.unit = "ms";
  else if (ends_with(head, "_pct") || ends_with(head, "_pct_max") || ends_with(head, "_pct_axis")) i.unit = "%";
  else if (ends_with(head, "_deg")) i.unit = "°";
  else if (ends_with(head, "_s")) i.unit = "s";
  else if (ends_with(head, "_us")) i.unit = "µs";
  if (starts_with(key, "within_tolerance_pct")) i.better = Better::higher;
  else if (starts_with(key, "tracking_error_deg.") && ends_with(key, ".mean")) i.better = Better::closer_to_zero;
  else if (starts_with(key, "steps.")) i.better = ends_with(key, ".steps") ? Better::none : Better::higher;
  else if (starts_with(key, "rise_time_ms") || starts_with(key, "overshoot_pct") || starts_with(key, "settling_time") ||
           starts_with(key, "static_error_deg") || starts_with(key, "tracking_error_deg") ||
           starts_with(key, "noise_std_deg"))
    i.better = Better::lower;
  i.non_negative = !(starts_with(key, "tracking_error_deg.") && ends_with(key, ".mean"));
  return i;
}

Summary summarize_metric(const std::string& key, const std::vector<double>& values, double confidence) {
  return summarize(values, confidence, metric_info(key).non_negative ? Interval::bootstrap : Interval::student_t);
}

bool is_bookkeeping_key(const std::string& key) {
  return key == "wall_time_s" || key == "cycles" || key == "overruns" || key == "samples" || key == "duration_s" ||
         key == "holds" || starts_with(key, "cycle_us.") || starts_with(key, "tolerance_deg.");
}

const std::vector<std::string>& compared_metric_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& h : headline_metric_keys())
      if (!is_bookkeeping_key(h)) k.push_back(h);
    for (const char* axis : {"rx", "ry"})
      for (const char* c : {"steps", "risen", "settled"}) k.push_back(std::string("steps.") + axis + "." + c);
    return k;
  }();
  return keys;
}

std::vector<double> values_of(const VariantRuns& v, const std::string& key, const std::vector<std::uint64_t>& seeds) {
  std::vector<double> out;
  for (const auto s : seeds) {
    double x = kNaN;
    for (std::size_t i = 0; i < v.seeds.size(); ++i)
      if (v.seeds[i] == s)
        if (const double* p = lookup(v.runs[i], key)) x = *p;
    out.push_back(x);
  }
  return out;
}

std::vector<IdenticalGroup> identical_groups(const std::vector<VariantRuns>& variants) {
  std::vector<IdenticalGroup> groups;
  std::vector<bool> grouped(variants.size(), false);
  // 0: differ, 1: equal to the tolerance, 2: bit-identical.
  auto same = [&](const VariantRuns& a, const VariantRuns& b) {
    const auto seeds = common_seeds(a, b);
    if (seeds.empty()) return 0;
    int level = 2;
    for (const auto& key : all_keys({a, b})) {
      if (is_bookkeeping_key(key)) continue;
      const auto x = values_of(a, key, seeds), y = values_of(b, key, seeds);
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (std::isnan(x[i]) && std::isnan(y[i])) continue;
        if (!numerically_equal(x[i], y[i])) return 0;
        if (x[i] != y[i]) level = 1;
      }
    }
    return level;
  };
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (grouped[i]) continue;
    IdenticalGroup g{{i}, true};
    for (std::size_t j = i + 1; j < variants.size(); ++j) {
      if (grouped[j]) continue;
      if (const int level = same(variants[i], variants[j]); level > 0) {
        g.variants.push_back(j);
        g.exact = g.exact && level == 2;
        grouped[j] = true;
      }
    }
    if (g.variants.size() > 1) groups.push_back(g);
  }
  return groups;
}

std::vector<RankRow> rank_variants(const std::vector<VariantRuns>& variants, const std::string& key, double alpha) {
  const MetricInfo info = metric_info(key);
  auto score = [&](double v) {
    if (info.better == Better::closer_to_zero) return std::abs(v);
    return info.better == Better::higher ? -v : v;  // lower score is better
  };
  std::vector<RankRow> rows;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    RankRow r;
    r.variant = i;
    r.summary = summarize_metric(key, values_of(variants[i], key, variants[i].seeds));
    rows.push_back(r);
  }
  std::stable_sort(rows.begin(), rows.end(), [&](const RankRow& a, const RankRow& b) {
    const bool fa = std::isfinite(a.summary.mean), fb = std::isfinite(b.summary.mean);
    if (fa != fb) return fa;
    return fa && score(a.summary.mean) < score(b.summary.mean);
  });
  if (rows.empty()) return rows;
  const VariantRuns& best = variants[rows.front().variant];
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const VariantRuns& v = variants[rows[k].variant];
    const auto seeds = common_seeds(v, best);
    std::vector<double> a = values_of(v, key, seeds), b = values_of(best, key, seeds);
    if (info.better == Better::closer_to_zero) {
      for (auto& x : a) x = std::abs(x);
      for (auto& x : b) x = std::abs(x);
    }
    rows[k].vs_best = paired_t_test(a, b);
  }
  std::vector<double> p;
  for (std::size_t k = 1; k < rows.size(); ++k) p.push_back(rows[k].vs_best.p);
  const auto adjusted = holm_adjusted(p);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    rows[k].p_holm = adjusted[k - 1];
    rows[k].significant = !rows[k].vs_best.equal && std::isfinite(rows[k].p_holm) && rows[k].p_holm < alpha;
  }
  return rows;
}

namespace {

std::string identical_section(const std::vector<VariantRuns>& variants) {
  const auto groups = identical_groups(variants);
  if (groups.empty()) return "";
  std::string out =
      "## Identical variants\n\nThese variants gave the same value of every metric on every common seed, "
      "to a relative 1e-9 (floating-point rounding): the swept setting changed nothing in these runs.\n\n";
  for (const auto& g : groups) {
    out += "-";
    for (const auto i : g.variants) out += " `" + variants[i].name + "`";
    out += g.exact ? "\n" : " (equal to a relative 1e-9, not bit for bit)\n";
  }
  return out + "\n";
}

std::string interval_text(const Summary& s) {
  return std::isfinite(s.ci_low) ? "[" + num(s.ci_low) + ", " + num(s.ci_high) + "]" : "";
}

std::string significance_text(const RankRow& r) {
  if (r.vs_best.equal) return "no (equal)";
  return r.significant ? "yes" : "no";
}

std::string ranking_section(const std::vector<VariantRuns>& variants, const GridComparisonOptions& o) {
  const auto rows = rank_variants(variants, o.rank, o.alpha);
  const MetricInfo info = metric_info(o.rank);
  std::size_t m = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) m += std::isfinite(rows[k].vs_best.p) ? 1 : 0;
  std::string out = "## Ranking by " + o.rank + (info.unit.empty() ? "" : " (" + info.unit + ")") + ", " +
                    to_string(info.better) + " is better\n\n";
  out += "Against the best: paired t-test over the common seeds (two-sided), p corrected for the " + std::to_string(m) +
         " comparisons with the best by Holm's step-down method; significant when the "
         "corrected p < " +
         num(o.alpha) +
         ". Runs equal on every seed to a relative 1e-9 are equal, never significant.\n\n"
         "| rank | variant | mean | 95 % CI | s | n | Δ vs best | p | p (Holm) | significant |\n"
         "|---:|---|---:|---|---:|---:|---:|---:|---:|---|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    const bool best = k == 0;
    const bool failed = variants[r.variant].runs.empty();
    out += "| " + std::to_string(k + 1) + " | " + variants[r.variant].name + " | " +
           (failed ? std::string("failed") : num(r.summary.mean)) + " | " + interval_text(r.summary) + " | " +
           num(r.summary.sd) + " | " + std::to_string(r.summary.n) + " | " +
           (best ? "best" : num(r.vs_best.mean_difference)) + " | " + (best ? "" : pvalue(r.vs_best.p)) + " | " +
           (best ? "" : pvalue(r.p_holm)) + " | " + (best ? "" : significance_text(r)) + " |\n";
  }
  return out + "\n";
}

std::string metric_cell(const VariantRuns& v, const std::string& key) {
  if (v.runs.empty()) return "failed";
  const Summary s = summarize_metric(key, values_of(v, key, v.seeds));
  if (s.n == 0) return "n/a";
  std::string cell = num(s.mean);
  if (std::isfinite(s.ci_high)) cell += " " + interval_text(s) + " (s " + num(s.sd) + ")";
  if (s.n != v.seeds.size()) cell += " n=" + std::to_string(s.n);
  return cell;
}

std::string metrics_section(const std::vector<VariantRuns>& variants) {
  std::string out = "## Metrics\n\n| metric | unit | better |";
  for (const auto& v : variants) out += " " + v.name + " |";
  out += "\n|---|---|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) out += "---:|";
  out += "\n";
  for (const auto& key : compared_metric_keys()) {
    const MetricInfo info = metric_info(key);
    out += "| " + key + " | " + info.unit + " | " + to_string(info.better) + " |";
    for (const auto& v : variants) out += " " + metric_cell(v, key) + " |";
    out += "\n";
  }
  return out;
}

std::string failed_section(const std::vector<VariantRuns>& variants) {
  std::string out;
  for (const auto& v : variants)
    for (const auto& f : v.failed) out += "| " + v.name + " | " + std::to_string(f.seed) + " | " + f.error + " |\n";
  if (out.empty()) return "";
  return "## Failed runs\n\nThese runs did not finish; their variants' figures are over the other seeds "
         "(\"failed\" when none finished).\n\n| variant | seed | error |\n|---|---:|---|\n" +
         out + "\n";
}

}  // namespace

std::string grid_comparison_markdown(const std::vector<VariantRuns>& variants, const GridComparisonOptions& o) {
  std::string out = "# " + o.title + "\n\n";
  for (const auto& n : o.notes) out += n + "\n";
  if (!o.notes.empty()) out += "\n";
  out +=
      "Each cell: mean [95 % confidence interval of the mean over the seeds] (standard deviation s), and the "
      "number of seeds (n) when it differs across variants. The interval is a bootstrap percentile interval "
      "(10 000 resamples) for a metric that cannot be negative, so it stays inside the values' range; "
      "Student t (n − 1 degrees of freedom) for a signed mean. docs/metrics.md defines every metric.\n\n";
  out += failed_section(variants) + identical_section(variants);
  if (!o.rank.empty()) out += ranking_section(variants, o);
  out += metrics_section(variants);
  out += "\nSeeds per variant:";
  for (const auto& v : variants) {
    out += " " + v.name + " (";
    for (std::size_t i = 0; i < v.seeds.size(); ++i) out += (i ? "," : "") + std::to_string(v.seeds[i]);
    out += ")";
  }
  out += ".\nRise time and overshoot: medians over the steps that rose (steps.<axis>.risen of steps.<axis>.steps).\n";
  return out;
}

std::string grid_comparison_csv(const std::vector<VariantRuns>& variants) {
  std::vector<std::string> axes;
  for (const auto& v : variants)
    for (const auto& c : v.coordinates)
      if (std::find(axes.begin(), axes.end(), c.first) == axes.end()) axes.push_back(c.first);
  std::string out = "variant";
  for (const auto& a : axes) out += "," + csv_field(a);
  out += ",metric,unit,better,n,mean,std,ci95_low,ci95_high,interval\n";
  for (const auto& v : variants) {
    std::string head = csv_field(v.name);
    for (const auto& a : axes) {
      std::string value;
      for (const auto& c : v.coordinates)
        if (c.first == a) value = c.second;
      head += "," + csv_field(value);
    }
    for (const auto& key : compared_metric_keys()) {
      const MetricInfo info = metric_info(key);
      const Summary s = summarize_metric(key, values_of(v, key, v.seeds));
      out += head + "," + key + "," + info.unit + "," + to_string(info.better) + "," + std::to_string(s.n) + "," +
             full(s.mean) + "," + full(s.sd) + "," + full(s.ci_low) + "," + full(s.ci_high) + "," +
             to_string(s.interval) + "\n";
    }
  }
  return out;
}

std::string grid_runs_csv(const std::vector<VariantRuns>& variants) {
  const auto keys = all_keys(variants);
  std::string out = "variant,seed";
  for (const auto& k : keys) out += "," + k;
  out += "\n";
  for (const auto& v : variants)
    for (std::size_t i = 0; i < v.runs.size(); ++i) {
      out += csv_field(v.name) + "," + std::to_string(v.seeds[i]);
      for (const auto& k : keys) {
        const double* x = lookup(v.runs[i], k);
        out += "," + (x ? exact(*x) : std::string());
      }
      out += "\n";
    }
  return out;
}

int write_grid_comparison(const std::vector<VariantRuns>& variants, const fs::path& out, const GridComparisonOptions& o,
                          std::ostream& log, std::ostream& err) {
  const auto keys = all_keys(variants);
  std::vector<std::string> asked = o.plot_metrics;
  if (!o.rank.empty()) asked.push_back(o.rank);
  for (const auto& k : asked) {
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
    err << "compare: no metric '" << k << "'; the metrics are:";
    for (const auto& key : keys)
      if (!is_bookkeeping_key(key)) err << " " << key;
    err << "\n";
    return 1;
  }
  fs::create_directories(out);
  std::ofstream(out / "comparison.md") << grid_comparison_markdown(variants, o);
  std::ofstream(out / "comparison.csv") << grid_comparison_csv(variants);
  std::ofstream(out / "runs.csv") << grid_runs_csv(variants);
  log << "wrote " << (out / "comparison.md").string() << ", comparison.csv and runs.csv\n";
  for (const auto& g : identical_groups(variants)) {
    log << "identical variants (same metrics on every common seed" << (g.exact ? "" : ", to a relative 1e-9") << "):";
    for (const auto i : g.variants) log << " " << variants[i].name;
    log << "\n";
  }
  for (const auto& key : o.plot_metrics) {
    std::vector<IntervalRow> rows;
    for (const auto& v : variants) {
      IntervalRow r;
      r.name = v.name;
      r.values = values_of(v, key, v.seeds);
      const Summary s = summarize_metric(key, r.values);
      r.mean = s.mean;
      r.low = s.ci_low;
      r.high = s.ci_high;
      rows.push_back(std::move(r));
    }
    IntervalStyle style;
    style.non_negative = metric_info(key).non_negative;
    style.interval = style.non_negative ? "95 % CI (bootstrap)" : "95 % CI (Student t)";
    const PlotResult pr = plot_intervals(rows, label_of(key), key + " over seeds", "metric_" + file_safe(key),
                                         out / "plots", o.plot, style);
    for (const auto& m : pr.messages) err << "compare: " << m << "\n";
    for (const auto& f : pr.figures)
      for (const auto& file : f.files) log << "wrote " << file.string() << "\n";
  }
  return 0;
}

}  // namespace mint::experiment
