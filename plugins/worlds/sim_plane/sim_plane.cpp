// sim_plane: the simulated world of the paper's experiment: a target plane carried by a second
// robot (origin pose, Fig. 8 pattern file, per-segment actuation noise), advanced every cycle
// from the state the robot reported (FIST, FSOLL, stamp or IPOC). It offers the service
// "sim_world" (sensors with source: sim cast their beams into it), records the plane, the
// pattern, the flange poses and the truth in the report frames, and may end the run at the
// pattern's end. It knows no robot plugin: sim_kuka and kuka_rsi (loopback) drive it alike.
#include "beam_cast.hpp"
#include "plane_motion.hpp"
#include "world_block.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>

#include <optional>
#include <string>
#include <vector>

namespace {

using namespace mint;
using sdk::Pose;
using sdk::Result;
using sdk::TimeNs;

class SimPlane final : public sdk::World, public sdk::SimWorld {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"plane", sdk::ParamType::map, true, "", nullptr,
       "the plane's origin pose in BASE: { xyz_mm: [x, y, z], abc_deg: [a, b, c] }; plane z = the surface normal "
       "pointing away from the module"},
      {"pattern", sdk::ParamType::string, false, "", nullptr,
       "pattern file (relative to the config): how the plane turns; without it the plane stays at its origin"},
      {"actuation_noise_deg", sdk::ParamType::number, false, "deg", "0.05",
       "positioning error of the robot carrying the plane, uniform in +-this on A, B and C, drawn once per segment", 0,
       10},
      {"stop_at_pattern_end", sdk::ParamType::boolean, false, "", "true",
       "end the run at the pattern's end (advance() returns stopped; over RSI the controller is sent Stop)"},
      {"time", sdk::ParamType::string, false, "", "stamp",
       "the world's clock: stamp (the robot state's stamp since the first state: sim_kuka) or ipoc (IPOC counts "
       "since the first packet times ipoc_unit_ms: a controller over RSI)"},
      {"ipoc_unit_ms", sdk::ParamType::number, false, "ms", "1",
       "with time: ipoc, the time one IPOC count stands for (1: RSI 3.x; RSI 2.x: the cycle period)", 0.001, 1000},
      {"report_frames", sdk::ParamType::map, false, "", nullptr,
       "frames fixed to the flange to write the truth in: { NAME: { xyz_mm, abc_deg } } (F_H_frame, e.g. a "
       "module's mount); channels NAME.true_rx_deg, NAME.true_ry_deg, NAME.{a,b,c}_deg"},
  };

  explicit SimPlane(const sdk::CreateContext& ctx)
      : instance_(ctx.instance_name), events_(ctx.events), period_ns_(ctx.cycle.period_ns) {
    sim::WorldBlock block = sim::read_world_block(ctx.params, ctx.seed);
    stop_at_pattern_end_ = block.stop_at_pattern_end;
    time_source_ = block.time;
    ipoc_unit_ns_ = block.ipoc_unit_ns;
    clock_.emplace(block.time, block.ipoc_unit_ns);
    frames_ = std::move(block.report_frames);
    motion_ = std::move(block.motion);
    plane_ = motion_->pose_at(0);
    channels_.emplace(ctx.channels, ctx.instance_name, frames_);
    // Sensors, robot and modules are created after the world and find it here.
    ctx.services.add(sdk::SimWorld::kServiceName, static_cast<sdk::SimWorld*>(this));
  }

  void report(sdk::ReportSink& sink) const override {
    sink.number("advances", static_cast<double>(advances_));
    sink.number("time_s", static_cast<double>(clock_->now_ns()) * 1e-9);
    const auto& p = motion_->pattern();
    sink.number("pattern_duration_s", p ? static_cast<double>(p->duration_ns()) * 1e-9 : 0.0);
    sink.text("pattern_ended", pattern_ended_ ? "yes" : "no");
    sink.text("time", time_source_ == sim::TimeSource::ipoc ? "ipoc" : "stamp");
  }

  // A pattern that ends, and the run ends with it.
  bool ends_run() const noexcept override { return stop_at_pattern_end_ && motion_->pattern().has_value(); }

  // --- SimWorld
  double cast_beam_mm(const sdk::Beam& beam_in_flange) const noexcept override {
    return sim::cast_beam_mm(fist_, beam_in_flange, plane_);
  }
  Pose true_flange_in_base() const noexcept override { return fist_; }
  Pose plane_in_base() const noexcept override { return plane_; }
  TimeNs sim_time_ns() const noexcept override { return clock_->now_ns(); }

 protected:
  Result on_advance(const sdk::RobotState& robot) override {
    ++advances_;
    const TimeNs now = clock_->advance(robot.stamp_ns, robot.ipoc);
    check_ipoc_unit();
    // A pose that is not finite is no pose: the flange stays where it was last seen.
    if (robot.fist.matrix().allFinite()) fist_ = robot.fist;
    if (robot.fsoll.matrix().allFinite()) fsoll_ = robot.fsoll;
    plane_ = motion_->pose_at(now);
    channels_->publish(*motion_, now, plane_, fist_, fsoll_);
    const auto& pattern = motion_->pattern();
    if (pattern && now >= pattern->duration_ns() && !pattern_ended_) {
      pattern_ended_ = true;
      if (stop_at_pattern_end_)
        events_.post({now, sdk::EventLevel::info, instance_.c_str(), "end of the target-plane pattern at {} s",
                      static_cast<double>(now) * 1e-9, sdk::kNaN});
    }
    return stop_at_pattern_end_ && pattern_ended_ ? Result::stopped : Result::ok;
  }

 private:
  // Once the IPOC has moved: a step times ipoc_unit_ms that is not the cycle period means the
  // plane runs at another speed than the controller (wrong ipoc_unit_ms for this RSI version).
  void check_ipoc_unit() noexcept {
    if (time_source_ != sim::TimeSource::ipoc || ipoc_unit_checked_ || clock_->first_ipoc_step() == 0) return;
    ipoc_unit_checked_ = true;
    const auto step_ns = static_cast<std::int64_t>(clock_->first_ipoc_step()) * ipoc_unit_ns_;
    if (period_ns_ > 0 && step_ns != period_ns_)
      events_.post({clock_->now_ns(), sdk::EventLevel::warn, instance_.c_str(),
                    "IPOC step {} x ipoc_unit_ms is not the cycle period ({} ms): the world runs at another speed",
                    static_cast<double>(clock_->first_ipoc_step()), static_cast<double>(period_ns_) / 1e6});
  }

  std::string instance_;
  sdk::EventSink& events_;
  std::int64_t period_ns_;
  bool stop_at_pattern_end_ = true;
  sim::TimeSource time_source_ = sim::TimeSource::stamp;
  std::int64_t ipoc_unit_ns_ = 1'000'000;
  bool ipoc_unit_checked_ = false;
  std::optional<sim::WorldClock> clock_;
  std::vector<sim::ReportFrame> frames_;  // before channels_, which refers to it
  std::optional<sim::PlaneMotion> motion_;
  std::optional<sim::WorldChannels> channels_;
  Pose fist_ = Pose::Identity();
  Pose fsoll_ = Pose::Identity();
  Pose plane_ = Pose::Identity();
  std::uint64_t advances_ = 0;
  bool pattern_ended_ = false;
};

}  // namespace

MINT_PLUGIN(
    SimPlane, "sim_plane", "0.1.0",
    "Simulated target plane (origin pose, pattern file, actuation noise), advanced from the robot's reported pose")
