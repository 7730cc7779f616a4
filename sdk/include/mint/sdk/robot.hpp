#pragma once
// Robot interface kind: reads the robot's state and sends it incremental corrections.
//
// With `cycle.clock: robot` the robot paces the cycle: receive() blocks until the controller's
// packet arrives (or the timeout passes) and the reply is due within the cycle. With the
// `realtime` and `offline` clocks the core calls receive() once per tick and it must not block
// (a simulated robot advances its simulation by one period there).
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

namespace mint::sdk {

class RobotInterface : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::robot;

  Result receive(TimeNs timeout_ns, RobotState& out) noexcept {
    try {
      return on_receive(timeout_ns, out);
    } catch (...) {
      out.valid = false;
      return Result::plugin_threw;
    }
  }
  // Sends this cycle's increment (already merged and limited by the core).
  Result send(const Correction& c) noexcept {
    try {
      return on_send(c);
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  // Ends the motion safely (RSI: zero correction with Stop). May be called from the watchdog
  // thread: it must be safe to call concurrently with nothing else of this robot running.
  Result stop() noexcept {
    try {
      return on_stop();
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  virtual RobotLimits limits() const noexcept = 0;
  // True when receive() waits for the controller (clock: robot).
  virtual bool paces_cycle() const noexcept { return false; }
  // After receive() returned stopped: why, in words, for the run's stop reason (e.g.
  // "controller silent for 5 s (last IPOC 1200, 127.0.0.1:40000)"); nullptr: the core says
  // "robot stopped". The text stays valid until the next receive().
  virtual const char* stop_reason() const noexcept { return nullptr; }

 protected:
  virtual Result on_receive(TimeNs timeout_ns, RobotState& out) = 0;
  virtual Result on_send(const Correction& c) = 0;
  virtual Result on_stop() = 0;
};

}  // namespace mint::sdk
