// sim_kuka: a simulated KUKA robot with RSI-style incremental flange corrections. It simulates
// only the robot; the target plane is a world plugin's (plugins/worlds/sim_plane), which the core
// advances from the state reported here.
//
// receive() number k (k = 0, 1, ...) reports the robot at t = k * cycle period (stamp_ns = t,
// ipoc = k):
//   1. the increment sent after receive() k - transport_delay_cycles is applied to FSOLL
//      (FSOLL <- FSOLL * delta, delta in the flange frame), unless it would break a total limit;
//   2. FIST follows FSOLL (first-order lag servo_lag_ms, or at once).
// send() clips the increment to the per-cycle limits (the one clipping rule, mint/sdk/step_limit.hpp)
// and queues it. Never paces the cycle.
#include "sim_geometry.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/history.hpp>
#include <mint/sdk/pose_params.hpp>
#include <mint/sdk/robot.hpp>
#include <mint/sdk/step_limit.hpp>

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace mint;
using sdk::Pose;
using sdk::Result;
using sdk::TimeNs;

double positive(const sdk::Params& p, std::string_view key) {
  const double v = p.number(key);
  if (!(v > 0.0)) p.fail(key, "must be > 0 (a limit of zero would forbid every correction)");
  return v;
}

class SimKuka final : public sdk::RobotInterface {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"start_flange", sdk::ParamType::map, true, "", nullptr,
       "B_H_F at the start: { xyz_mm: [x, y, z], abc_deg: [a, b, c] }"},
      {"transport_delay_cycles", sdk::ParamType::integer, false, "cycles", "2",
       "cycles from send() to the increment's effect in FSOLL", 1, 100},
      {"servo_lag_ms", sdk::ParamType::number, false, "ms", "0", "first-order lag of FIST behind FSOLL; 0 = none", 0,
       1e4},
      {"max_step_rotation_deg", sdk::ParamType::number, true, "deg", nullptr,
       "per-cycle limit of the increment's rotation angle; beyond it the increment is clipped", 0, 180},
      {"max_step_translation_mm", sdk::ParamType::number, true, "mm", nullptr,
       "per-cycle limit of the increment's translation; beyond it the increment is clipped", 0, 1e4},
      {"max_total_rotation_deg", sdk::ParamType::number, false, "deg", nullptr,
       "optional: FSOLL may not turn further than this from its pose at activation", 0, 180},
      {"max_total_translation_mm", sdk::ParamType::number, false, "mm", nullptr,
       "optional: FSOLL may not move further than this from its pose at activation", 0, 1e5},
      {"faults", sdk::ParamType::list, false, "", nullptr,
       "injected robot faults [{kind: invalid_state, error or throw, at_s, for_s}] (docs/safety.md)"},
  };

  explicit SimKuka(const sdk::CreateContext& ctx) : instance_(ctx.instance_name), channels_(ctx.channels) {
    const sdk::Params& p = ctx.params;
    period_ns_ = ctx.cycle.period_ns > 0 ? ctx.cycle.period_ns : 12'000'000;
    delay_ = static_cast<int>(p.integer("transport_delay_cycles"));
    servo_lag_ms_ = p.number("servo_lag_ms");
    max_step_rot_rad_ = sdk::deg2rad(positive(p, "max_step_rotation_deg"));
    max_step_trans_mm_ = positive(p, "max_step_translation_mm");
    if (p.has("max_total_rotation_deg")) max_total_rot_rad_ = sdk::deg2rad(positive(p, "max_total_rotation_deg"));
    if (p.has("max_total_translation_mm")) max_total_trans_mm_ = positive(p, "max_total_translation_mm");
    if (p.has("faults")) read_faults(p.child("faults"));

    start_flange_ = sdk::pose_from_params(p.child("start_flange"));
    fsoll_ = fist_ = activation_fsoll_ = start_flange_;

    pending_.push(Pending{});  // takes what is sent before the first receive()

    auto add = [&](const char* signal) { return ctx.channels.add(std::string(ctx.instance_name) + "." + signal); };
    ch_.step_rotation = add("step_rotation_deg");
    ch_.step_clipped = add("step_clipped");
    ch_.clipped_steps = add("clipped_steps");
  }

  // --- RobotInterface
  sdk::RobotLimits limits() const noexcept override { return {max_step_trans_mm_, max_step_rot_rad_, delay_}; }

  void report(sdk::ReportSink& sink) const override {
    sink.number("ticks", static_cast<double>(received_));
    sink.number("clipped_steps", static_cast<double>(clipped_steps_));
    sink.number("total_limit_rejections", static_cast<double>(total_rejections_));
    sink.number("invalid_commands", static_cast<double>(invalid_commands_));
    sink.number("max_step_rotation_deg_requested", sdk::rad2deg(max_requested_rot_rad_));
    sink.number("transport_delay_cycles", delay_);
  }

 protected:
  Result on_activate() override {
    active_ = true;
    activation_fsoll_ = fsoll_;
    return Result::ok;
  }
  Result on_deactivate() override {
    active_ = false;
    return Result::ok;
  }

  Result on_receive(TimeNs, sdk::RobotState& out) override {
    if (has_received_) ++tick_;
    has_received_ = true;
    ++received_;
    now_ns_ = static_cast<TimeNs>(tick_) * period_ns_;

    // 1. the increment whose transport delay expires now (sent delay_ receives ago)
    if (pending_.size() >= static_cast<std::size_t>(delay_)) {
      const Pending& due = pending_.ago(static_cast<std::size_t>(delay_) - 1);
      if (due.valid) apply_to_fsoll(due.delta);
    }
    pending_.push(Pending{});  // what is sent in this cycle
    // 2. the servo
    if (servo_lag_ms_ > 0.0 && tick_ > 0) {
      const double alpha = 1.0 - std::exp(-static_cast<double>(period_ns_) * 1e-6 / servo_lag_ms_);
      fist_ = sim::approach(fist_, fsoll_, alpha);
    } else {
      fist_ = fsoll_;
    }
    out.stamp_ns = now_ns_;
    out.ipoc = tick_;
    out.fist = fist_;
    out.fsoll = fsoll_;
    out.late_replies = 0;
    out.valid = true;
    channels_.set(ch_.clipped_steps, static_cast<double>(clipped_steps_));
    if (const RobotFault f = fault_at(now_ns_); f != RobotFault::none) {
      if (f == RobotFault::raise) throw std::runtime_error("injected fault: receive() throws");
      if (f == RobotFault::error) return Result::error;
      out.valid = false;  // invalid_state
    }
    return stopped_.load() ? Result::stopped : Result::ok;
  }

  // Injected faults of the robot interface (`faults:`), for the fault scenarios and tests.
  enum class RobotFault { none, invalid_state, error, raise };
  struct RobotFaultWindow {
    RobotFault kind;
    TimeNs start_ns, end_ns;
  };
  void read_faults(const sdk::Params& list) {
    if (!list.is_list()) list.fail("", "expected a list of {kind, at_s, for_s}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const sdk::Params e = list.at(i);
      e.reject_unknown_keys({"kind", "at_s", "for_s"});
      const std::string k = e.string("kind");
      RobotFaultWindow w{RobotFault::none, 0, std::numeric_limits<TimeNs>::max()};
      if (k == "invalid_state") w.kind = RobotFault::invalid_state;
      else if (k == "error") w.kind = RobotFault::error;
      else if (k == "throw") w.kind = RobotFault::raise;
      else e.fail("kind", "expected invalid_state, error or throw, got '" + k + "'");
      w.start_ns = static_cast<TimeNs>(std::llround(e.number_in("at_s", 0.0, 1e7) * 1e9));
      if (e.has("for_s"))
        w.end_ns = w.start_ns + static_cast<TimeNs>(std::llround(e.number_in("for_s", 0.0, 1e7) * 1e9));
      faults_.push_back(w);
    }
  }
  RobotFault fault_at(TimeNs t) const noexcept {
    for (const auto& w : faults_)
      if (t >= w.start_ns && t < w.end_ns) return w.kind;
    return RobotFault::none;
  }
  std::vector<RobotFaultWindow> faults_;

  Result on_send(const sdk::Correction& c) override {
    channels_.set(ch_.step_clipped, 0.0);
    if (stopped_.load()) return Result::stopped;
    if (c.stop_requested) {
      stopped_.store(true);
      return Result::stopped;
    }
    if (!active_) return Result::not_configured;
    Pose delta = c.delta;
    if (!sdk::is_rigid(delta)) {
      ++invalid_commands_;  // never a command from garbage
      return Result::invalid_input;
    }
    const double requested = sdk::rotation_angle_rad(delta.linear());
    if (requested > max_requested_rot_rad_) max_requested_rot_rad_ = requested;
    const sdk::StepLimit limit{max_step_rot_rad_, max_step_trans_mm_, sdk::kDownstreamTolerance};
    const bool clipped = sdk::limit_step(delta, limit) == sdk::StepOutcome::scaled;
    if (clipped) ++clipped_steps_;
    Pending slot = pending_.newest();
    slot.delta = slot.valid ? Pose(slot.delta * delta) : delta;  // several sends in one cycle compose
    slot.valid = true;
    pending_.replace_newest(slot);
    channels_.set(ch_.step_rotation, sdk::rad2deg(sdk::rotation_angle_rad(delta.linear())));
    channels_.set(ch_.step_clipped, clipped ? 1.0 : 0.0);
    channels_.set(ch_.clipped_steps, static_cast<double>(clipped_steps_));
    return Result::ok;
  }

  Result on_stop() override {
    stopped_.store(true);
    return Result::ok;
  }

 private:
  struct Pending {
    Pose delta = Pose::Identity();
    bool valid = false;
  };

  void apply_to_fsoll(const Pose& delta) noexcept {
    const Pose next = sdk::rigid(fsoll_ * delta);  // keep the accumulated setpoint rigid
    if (max_total_rot_rad_ || max_total_trans_mm_) {
      const Pose from_activation = activation_fsoll_.inverse() * next;
      const bool too_far_rot =
          max_total_rot_rad_ && sdk::rotation_angle_rad(from_activation.linear()) > *max_total_rot_rad_;
      const bool too_far_trans =
          max_total_trans_mm_ && (next.translation() - activation_fsoll_.translation()).norm() > *max_total_trans_mm_;
      if (too_far_rot || too_far_trans) {
        ++total_rejections_;
        return;
      }
    }
    fsoll_ = next;
  }

  struct ChannelIds {
    sdk::OwnedChannel step_rotation, step_clipped, clipped_steps;
  };

  std::string instance_;
  sdk::Channels& channels_;
  ChannelIds ch_{};
  TimeNs period_ns_ = 12'000'000;
  int delay_ = 2;
  double servo_lag_ms_ = 0.0;
  double max_step_rot_rad_ = 0.0;
  double max_step_trans_mm_ = 0.0;
  std::optional<double> max_total_rot_rad_;
  std::optional<double> max_total_trans_mm_;

  Pose start_flange_ = Pose::Identity();
  Pose fsoll_ = Pose::Identity();
  Pose fist_ = Pose::Identity();
  Pose activation_fsoll_ = Pose::Identity();
  sdk::History<Pending, sdk::kMaxInFlightCycles> pending_;  // per cycle, what was sent in it
  static_assert(sdk::kMaxInFlightCycles >= 100, "transport_delay_cycles goes up to 100");

  std::uint64_t tick_ = 0;
  std::uint64_t received_ = 0;
  bool has_received_ = false;
  TimeNs now_ns_ = 0;
  bool active_ = false;
  std::atomic<bool> stopped_{false};
  std::uint64_t clipped_steps_ = 0;
  std::uint64_t total_rejections_ = 0;
  std::uint64_t invalid_commands_ = 0;
  double max_requested_rot_rad_ = 0.0;
};

}  // namespace

MINT_PLUGIN(
    SimKuka, "sim_kuka", "0.1.0",
    "Simulated KUKA robot (RSI-style increments, transport delay, servo lag, limits); the plane is a world plugin's")
