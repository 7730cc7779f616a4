#include "surface_world.hpp"

namespace mint::sim {

TargetWorld::TargetWorld(const sdk::CreateContext& ctx, WorldBlock block)
    : instance_(ctx.instance_name),
      events_(ctx.events),
      channels_table_(ctx.channels),
      period_ns_(ctx.cycle.period_ns) {
  stop_at_pattern_end_ = block.stop_at_pattern_end;
  time_source_ = block.time;
  ipoc_unit_ns_ = block.ipoc_unit_ns;
  clock_.emplace(block.time, block.ipoc_unit_ns);
  frames_ = std::move(block.report_frames);
  motion_ = std::move(block.motion);
  target_ = motion_->pose_at(0);
  channels_.emplace(ctx.channels, ctx.instance_name, frames_);
  // Sensors, robot and modules are created after the world and find it here.
  ctx.services.add(sdk::SimWorld::kServiceName, static_cast<sdk::SimWorld*>(this));
}

void TargetWorld::report(sdk::ReportSink& sink) const {
  sink.number("advances", static_cast<double>(advances_));
  sink.number("time_s", static_cast<double>(clock_->now_ns()) * 1e-9);
  const auto& p = motion_->pattern();
  sink.number("pattern_duration_s", p ? static_cast<double>(p->duration_ns()) * 1e-9 : 0.0);
  sink.text("pattern_ended", pattern_ended_ ? "yes" : "no");
  sink.text("time", time_source_ == TimeSource::ipoc ? "ipoc" : "stamp");
}

sdk::Result TargetWorld::on_advance(const sdk::RobotState& robot) {
  ++advances_;
  const sdk::TimeNs now = clock_->advance(robot.stamp_ns, robot.ipoc);
  check_ipoc_unit();
  // A pose that is not finite is no pose: the flange stays where it was last seen.
  if (robot.fist.matrix().allFinite()) fist_ = robot.fist;
  if (robot.fsoll.matrix().allFinite()) fsoll_ = robot.fsoll;
  target_ = motion_->pose_at(now);
  place_target(robot, now, target_);
  channels_->publish(*motion_, now, target_, fist_, fsoll_);
  for (std::size_t i = 0; i < frames_.size(); ++i) channels_->publish_truth(i, truth(fist_, frames_[i], target_));
  const auto& pattern = motion_->pattern();
  if (pattern && now >= pattern->duration_ns() && !pattern_ended_) {
    pattern_ended_ = true;
    if (stop_at_pattern_end_)
      events_.post({now, sdk::EventLevel::info, instance_.c_str(), "end of the target's pattern at {} s",
                    static_cast<double>(now) * 1e-9, sdk::kNaN});
  }
  if (program_ended()) return sdk::Result::stopped;
  return stop_at_pattern_end_ && pattern_ended_ ? sdk::Result::stopped : sdk::Result::ok;
}

// Once the IPOC has moved: a step times ipoc_unit_ms that is not the cycle period means the
// target runs at another speed than the controller (wrong ipoc_unit_ms for this RSI version).
void TargetWorld::check_ipoc_unit() noexcept {
  if (time_source_ != TimeSource::ipoc || ipoc_unit_checked_ || clock_->first_ipoc_step() == 0) return;
  ipoc_unit_checked_ = true;
  const auto step_ns = static_cast<std::int64_t>(clock_->first_ipoc_step()) * ipoc_unit_ns_;
  if (period_ns_ > 0 && step_ns != period_ns_)
    events_.post({clock_->now_ns(), sdk::EventLevel::warn, instance_.c_str(),
                  "IPOC step {} x ipoc_unit_ms is not the cycle period ({} ms): the world runs at another speed",
                  static_cast<double>(clock_->first_ipoc_step()), static_cast<double>(period_ns_) / 1e6});
}

}  // namespace mint::sim
