#pragma once
// Loading a configuration and creating its runtime, with the error reporting every command
// shares: a located configuration or plugin error goes to stderr with exit code 2.
#include <mint/cli/options.hpp>
#include <mint/core/config.hpp>
#include <mint/core/loader.hpp>
#include <mint/core/runtime.hpp>

#include <atomic>
#include <functional>
#include <optional>

namespace mint::cli {

struct SessionTweaks {
  std::optional<sdk::ClockKind> clock;
  bool check_only = false;  // mint check: the plugins open no socket (RunConfig::check_only)
};

// Loads the config (with --set overrides and tweaks), creates the runtime, calls `body`.
int with_runtime(const ConfigOptions& o, const SessionTweaks& tweaks, const std::function<int(core::Runtime&)>& body);

std::optional<sdk::ClockKind> parse_clock(const std::string& name);

// Runs a command's body; a configuration or plugin-loading error is printed as
// "mint: error: <located message>" with exit code 2, any other error with exit code 1.
int reporting_errors(const std::function<int()>& body);

// The end-of-run lines of `mint run` (stop reason, cycles, timing, rows, files).
void print_run_result(const core::RunResult& r);
// kExitFaultyRun (and a message naming the module) when a module was in fault on more than half
// of its ticks and `allowed` is false; kExitOk otherwise.
int faulty_run_status(const core::RunResult& r, bool allowed);

// SIGINT/SIGTERM set the flag that `stop_flag()` returns (RunOptions::stop_flag): the run stops
// at the next tick boundary with a zero correction and Stop, and its files are flushed.
void install_stop_signals();
const std::atomic<bool>* stop_flag();

}  // namespace mint::cli
