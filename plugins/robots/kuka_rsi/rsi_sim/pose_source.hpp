#pragma once
// The seam where a simulated world plugs into the controller simulator: what the KRL program
// commands (before RSI corrections), which axis angles to report, and a hook that sees the
// actual flange pose every cycle. The default holds one pose still.
#include <mint/rsi/codec.hpp>
#include <mint/sdk/types.hpp>

#include <cstdint>

namespace mint::rsi_sim {

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  // The programmed flange pose in BASE at controller cycle `cycle` (mm), without corrections.
  virtual sdk::Pose programmed_pose(std::uint64_t cycle) = 0;
  // Axis angles (deg) to report in AIPos/ASPos; no kinematics here, the source decides.
  virtual rsi::AxisValues axis_angles(std::uint64_t cycle) = 0;
  // The actual (delayed, corrected) flange pose the controller reports in RIst this cycle.
  virtual void on_actual_pose(std::uint64_t /*cycle*/, const sdk::Pose& /*fist*/) {}
};

// A program that holds one pose (RSI_MOVECORR with no programmed motion).
class HoldPose final : public PoseSource {
 public:
  HoldPose(const sdk::Pose& pose, const rsi::AxisValues& axes) : pose_(pose), axes_(axes) {}
  sdk::Pose programmed_pose(std::uint64_t) override { return pose_; }
  rsi::AxisValues axis_angles(std::uint64_t) override { return axes_; }

 private:
  sdk::Pose pose_;
  rsi::AxisValues axes_;
};

}  // namespace mint::rsi_sim
