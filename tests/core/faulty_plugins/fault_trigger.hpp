#pragma once
// Test plugins for the fault matrix: each does a plain job and, on the calls the test asks for,
// fails in one way (throws, returns an error, returns NaN, overruns, stalls, reports degenerate
// geometry). Never installed; built into a test-only plugin directory.
#include <mint/sdk/params.hpp>
#include <mint/sdk/plugin.hpp>

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

namespace mint_fault_test {

#define MINT_FAULT_TRIGGER_PARAMS                                                                        \
  {"mode", mint::sdk::ParamType::string,                                                                 \
   false,  "",                                                                                           \
   "none", "none | throw | error | nan | overrun | stall | degenerate"},                                 \
      {"at_call", mint::sdk::ParamType::integer, false, "", "0", "first faulty call (0-based)", 0, 1e9}, \
      {"for_calls", mint::sdk::ParamType::integer, false, "", "1", "number of faulty calls", 0, 1e9}, {  \
    "busy_ms", mint::sdk::ParamType::number, false, "ms", "5", "overrun: spin; stall: sleep", 0, 60000   \
  }

class FaultTrigger {
 public:
  enum class Mode { none, raise, error, nan, overrun, stall, degenerate };

  explicit FaultTrigger(const mint::sdk::Params& p) {
    const std::string m = p.string("mode");
    if (m == "none") mode_ = Mode::none;
    else if (m == "throw") mode_ = Mode::raise;
    else if (m == "error") mode_ = Mode::error;
    else if (m == "nan") mode_ = Mode::nan;
    else if (m == "overrun") mode_ = Mode::overrun;
    else if (m == "stall") mode_ = Mode::stall;
    else if (m == "degenerate") mode_ = Mode::degenerate;
    else p.fail("mode", "unknown mode '" + m + "'");
    at_ = static_cast<std::uint64_t>(p.integer("at_call"));
    for_ = static_cast<std::uint64_t>(p.integer("for_calls"));
    busy_ms_ = p.number("busy_ms");
  }

  // The fault of this call, after doing its time-related part (spinning, sleeping). Throws for
  // `throw`: the SDK wrapper must contain it.
  Mode next() {
    const std::uint64_t c = calls_++;
    const Mode m = c >= at_ && c < at_ + for_ ? mode_ : Mode::none;
    if (m == Mode::raise) throw std::runtime_error("injected: plugin throws");
    if (m == Mode::overrun) {
      const auto until =
          std::chrono::steady_clock::now() + std::chrono::microseconds(static_cast<long>(busy_ms_ * 1e3));
      while (std::chrono::steady_clock::now() < until) {
      }
    }
    if (m == Mode::stall) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(busy_ms_ * 1e3)));
    return m;
  }

 private:
  Mode mode_ = Mode::none;
  std::uint64_t at_ = 0, for_ = 1, calls_ = 0;
  double busy_ms_ = 5.0;
};

}  // namespace mint_fault_test
