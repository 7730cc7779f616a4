#pragma once
// What every simulated world of this folder shares (sim_plane, sim_surface): the target carried
// by a second robot (origin pose, pattern, actuation noise), its clock, its channels and the
// truth in the report frames, advanced every cycle from the state the robot reported. A world
// says only how a beam meets its target and what the truth in a frame is.
#include "world_block.hpp"

#include <mint/sdk/params.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mint::sim {

// The parameters both worlds take besides their target (their help is the documentation).
inline constexpr sdk::ParamSpec kPatternParam{
    "pattern",
    sdk::ParamType::string,
    false,
    "",
    nullptr,
    "pattern file (relative to the config): how the target turns; without it the target stays at its origin"};
inline constexpr sdk::ParamSpec kActuationNoiseParam{
    "actuation_noise_deg",
    sdk::ParamType::number,
    false,
    "deg",
    "0.05",
    "positioning error of the robot carrying the target, uniform in +-this on A, B and C, drawn once per segment",
    0,
    10};
inline constexpr sdk::ParamSpec kStopAtPatternEndParam{
    "stop_at_pattern_end",
    sdk::ParamType::boolean,
    false,
    "",
    "true",
    "end the run at the pattern's end (advance() returns stopped; over RSI the controller is sent Stop)"};
inline constexpr sdk::ParamSpec kTimeParam{
    "time",
    sdk::ParamType::string,
    false,
    "",
    "stamp",
    "the world's clock: stamp (the robot state's stamp since the first state: sim_kuka) or ipoc (IPOC counts "
    "since the first packet times ipoc_unit_ms: a controller over RSI)"};
inline constexpr sdk::ParamSpec kIpocUnitParam{
    "ipoc_unit_ms",
    sdk::ParamType::number,
    false,
    "ms",
    "1",
    "with time: ipoc, the time one IPOC count stands for (1: RSI 3.x; RSI 2.x: the cycle period)",
    0.001,
    1000};

class TargetWorld : public sdk::World, public sdk::SimWorld {
 public:
  TargetWorld(const sdk::CreateContext& ctx, WorldBlock block);

  void report(sdk::ReportSink& sink) const override;
  // A pattern that ends, and the run ends with it.
  bool ends_run() const noexcept override { return stop_at_pattern_end_ && motion_->pattern().has_value(); }
  // The channels (for a part program's own, added after the world's).
  sdk::Channels& channels() const noexcept { return channels_table_; }

  // --- SimWorld
  sdk::Pose true_flange_in_base() const noexcept override { return fist_; }
  sdk::Pose plane_in_base() const noexcept override { return target_; }
  sdk::TimeNs sim_time_ns() const noexcept override { return clock_->now_ns(); }

 protected:
  sdk::Result on_advance(const sdk::RobotState& robot) override;
  // The truth in report frame i, for the target at `target_in_base` and the flange at `fist`.
  virtual FrameTruth truth(const sdk::Pose& fist, const ReportFrame& frame,
                           const sdk::Pose& target_in_base) const noexcept = 0;
  // A part program may place the target itself (the pattern's pose is passed in) and end the run.
  virtual void place_target(const sdk::RobotState& /*robot*/, sdk::TimeNs /*now_ns*/, sdk::Pose& /*target*/) noexcept {}
  virtual bool program_ended() const noexcept { return false; }
  const std::vector<ReportFrame>& frames() const noexcept { return frames_; }

  const sdk::Pose& fist() const noexcept { return fist_; }
  const sdk::Pose& target() const noexcept { return target_; }
  const std::string& instance() const noexcept { return instance_; }

 private:
  void check_ipoc_unit() noexcept;

  std::string instance_;
  sdk::EventSink& events_;
  sdk::Channels& channels_table_;
  std::int64_t period_ns_;
  bool stop_at_pattern_end_ = true;
  TimeSource time_source_ = TimeSource::stamp;
  std::int64_t ipoc_unit_ns_ = 1'000'000;
  bool ipoc_unit_checked_ = false;
  std::optional<WorldClock> clock_;
  std::vector<ReportFrame> frames_;  // before channels_, which refers to it
  std::optional<PlaneMotion> motion_;
  std::optional<WorldChannels> channels_;
  sdk::Pose fist_ = sdk::Pose::Identity();
  sdk::Pose fsoll_ = sdk::Pose::Identity();
  sdk::Pose target_ = sdk::Pose::Identity();
  std::uint64_t advances_ = 0;
  bool pattern_ended_ = false;
};

}  // namespace mint::sim
