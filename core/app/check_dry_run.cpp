#include "check_dry_run.hpp"

#include <mint/sdk/run_directory.hpp>
#include <mint/sdk/types.hpp>

#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <random>

namespace mint::app {

namespace {

// A scratch folder for the dry run's files, removed when done.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / fmt::format("mint-check-{:x}", rd());
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// What a module's report (summary.json plugins.<module>) says about its faults: every non-zero
// count whose name speaks of a fault, and every sensor reading that was not valid (the SDK's
// "<sensor>.samples_<validity>" keys).
std::string fault_details(const sdk::RunDirectory& run, const std::string& module) {
  if (!run.summary_has({"plugins", module})) return "";
  std::string out;
  for (const std::string& key : run.summary_keys({"plugins", module})) {
    bool relevant = key.find("fault") != std::string::npos;
    for (int v = 1; v <= static_cast<int>(sdk::Validity::fault); ++v)
      relevant = relevant || key.ends_with(std::string("samples_") + sdk::to_string(static_cast<sdk::Validity>(v)));
    if (!relevant) continue;
    double value = 0;
    try {
      value = run.summary_number({"plugins", module, key});
    } catch (const sdk::RunDirectoryError&) {
      continue;  // not a number
    }
    if (value > 0) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", key, value);
  }
  return out;
}

}  // namespace

std::vector<std::string> dry_run_warnings(core::Runtime& runtime, std::uint64_t cycles) {
  if (cycles == 0 || runtime.config().cycle.clock != sdk::ClockKind::offline) return {};
  const ScratchDir scratch;
  auto log = spdlog::get("mint");
  const auto level = log ? log->level() : spdlog::level::info;
  if (log) log->set_level(spdlog::level::off);  // the check prints its own lines
  core::RunOptions options;
  options.out_dir = scratch.path();
  options.stop_after.cycles = cycles;
  options.no_live = true;  // the file's live view is for its runs: no page, no PlotJuggler stream
  const core::RunResult result = runtime.run(options);
  if (log) log->set_level(level);

  std::vector<std::string> warnings;
  const sdk::RunDirectory run(scratch.path());
  for (const auto& m : result.module_faults) {
    if (m.ticks == 0 || 2 * m.faulty_ticks <= m.ticks) continue;
    const std::string details = fault_details(run, m.name);
    warnings.push_back(
        fmt::format("a dry run of {} offline cycles: module '{}' was in fault on {} of its {} ticks{}{}; a run of this "
                    "configuration would do nothing (a simulated surface out of the sensors' range, a source that "
                    "gives no reading?)",
                    result.cycles, m.name, m.faulty_ticks, m.ticks, details.empty() ? "" : ": ", details));
  }
  // A plugin's own set-up finding (its report's `check_warning` text, docs/writing-a-plugin.md),
  // e.g. a layout whose curvature error on the simulated part exceeds the module's tolerance.
  if (run.summary_has({"plugins"}))
    for (const std::string& plugin : run.summary_keys({"plugins"}))
      if (run.summary_has({"plugins", plugin, "check_warning"}))
        warnings.push_back(fmt::format("{}: {}", plugin, run.summary_text({"plugins", plugin, "check_warning"})));
  const bool ended_normally = result.stop_reason == "completed" || result.stop_reason.starts_with("world ended");
  if (!ended_normally && result.cycles < cycles)
    warnings.push_back(
        fmt::format("a dry run of {} offline cycles stopped after {}: {}", cycles, result.cycles, result.stop_reason));
  return warnings;
}

}  // namespace mint::app
