#pragma once
// The sim_plane world's parameters (its `world: { plugin: sim_plane, params: {...} }` block), its
// clock and its recorded channels. A library apart from the plugin so tests can check it directly.
//
//   params:
//     plane: { xyz_mm: [x, y, z], abc_deg: [a, b, c] }   # the plane's origin pose in BASE
//     pattern: patterns/paper_fig8.yaml                  # optional: how the plane turns
//     actuation_noise_deg: 0.05                          # optional: positioning error per segment
//     stop_at_pattern_end: true                          # optional
//     time: stamp                                        # optional: stamp | ipoc
//     ipoc_unit_ms: 1                                    # optional, with time: ipoc
//     report_frames: { perp: { xyz_mm: [0, 0, 550] } }   # optional: F_H_frame of each frame
#include "plane_motion.hpp"

#include <mint/sdk/channels.hpp>
#include <mint/sdk/params.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mint::sim {

// A frame the world writes the truth in: F_H_frame, fixed to the flange (e.g. a module's mount),
// and the tool axis in it: the line through (drill_point_mm.x, .y, 0) along the frame's z. On a
// curved surface the truth is the normal where that axis meets the surface.
struct ReportFrame {
  std::string name;
  sdk::Pose flange_T_frame = sdk::Pose::Identity();
  sdk::Vec3 drill_point_mm = sdk::Vec3::Zero();
};

// Where the world's time comes from (docs/simulation.md, "The world's clock").
enum class TimeSource { stamp, ipoc };

struct WorldBlock {
  std::optional<PlaneMotion> motion;  // always set by read_world_block
  bool stop_at_pattern_end = true;
  TimeSource time = TimeSource::stamp;
  std::int64_t ipoc_unit_ns = 1'000'000;
  std::vector<ReportFrame> report_frames;
};

// Reads and validates the block (ConfigError located there on any problem). `seed` draws the
// actuation noise. `pose_key` names the origin pose ("plane" for sim_plane, "origin" for
// sim_surface); `more_keys` are the plugin's own keys beyond the common ones.
WorldBlock read_world_block(const sdk::Params& world, std::uint64_t seed, std::string_view pose_key = "plane",
                            const std::vector<std::string_view>& more_keys = {});

// The world's time from the robot states it is advanced with, in the cycle (no allocation).
//   stamp: t = stamp_ns - stamp_ns of the first state (sim_kuka: tick x period).
//   ipoc:  t = (IPOC - IPOC of the first state) x ipoc_unit; an IPOC that goes back is a new
//          RSI session, whose time continues from where the last one was.
// The time never goes back.
class WorldClock {
 public:
  WorldClock(TimeSource source, std::int64_t ipoc_unit_ns) : source_(source), ipoc_unit_ns_(ipoc_unit_ns) {}
  sdk::TimeNs advance(sdk::TimeNs stamp_ns, std::uint64_t ipoc) noexcept;
  sdk::TimeNs now_ns() const noexcept { return now_ns_; }
  // The first positive IPOC step seen (0 before the second state), for the unit check.
  std::uint64_t first_ipoc_step() const noexcept { return first_step_; }

 private:
  TimeSource source_;
  std::int64_t ipoc_unit_ns_;
  bool started_ = false;
  sdk::TimeNs stamp0_ = 0;
  std::uint64_t ipoc0_ = 0;
  sdk::TimeNs base_ns_ = 0;  // the time at ipoc0_
  std::uint64_t last_ipoc_ = 0;
  std::uint64_t first_step_ = 0;
  sdk::TimeNs now_ns_ = 0;
};

// The truth in one report frame: the true tilt of the plane in that frame (rx, ry, the
// convention of plane_math/tilt.hpp) and the frame's KUKA A, B, C in BASE, from FIST and the plane.
struct FrameTruth {
  double true_rx_deg, true_ry_deg, a_deg, b_deg, c_deg;
};
FrameTruth frame_truth(const sdk::Pose& fist, const sdk::Pose& flange_T_frame, const sdk::Pose& plane) noexcept;

// The truth in one report frame on a surface, in the surface's own frame: the normal where the
// frame's tool axis meets the surface (NaN tilt when it misses), and the frame's A, B, C in BASE.
// `hit_normal_in_base` is that normal in BASE, or NaN.
FrameTruth frame_truth_on_surface(const sdk::Pose& fist, const ReportFrame& frame,
                                  const sdk::Vec3& hit_normal_in_base) noexcept;

// The world's channels: <instance>.plane_{a,b,c}_deg, pattern_{a,b,c}_deg, pattern_segment,
// flange_{x,y,z}_mm, flange_{a,b,c}_deg (FIST), fsoll_{a,b,c}_deg, time_s, then per report
// frame F: F.true_rx_deg, F.true_ry_deg, F.a_deg, F.b_deg, F.c_deg. Added in this order.
// publish() writes all but the truth, publish_truth() one frame's truth.
class WorldChannels {
 public:
  WorldChannels(sdk::Channels& channels, std::string_view instance, const std::vector<ReportFrame>& frames);
  // In the cycle: no allocation.
  void publish(const PlaneMotion& motion, sdk::TimeNs now_ns, const sdk::Pose& plane, const sdk::Pose& fist,
               const sdk::Pose& fsoll) noexcept;
  void publish_truth(std::size_t frame, const FrameTruth& truth) noexcept;

 private:
  struct FrameIds {
    sdk::OwnedChannel true_rx, true_ry, a, b, c;
  };
  sdk::Channels& channels_;
  const std::vector<ReportFrame>& frames_;
  sdk::OwnedChannel plane_a_, plane_b_, plane_c_, pattern_a_, pattern_b_, pattern_c_, pattern_segment_;
  sdk::OwnedChannel flange_x_, flange_y_, flange_z_, flange_a_, flange_b_, flange_c_;
  sdk::OwnedChannel fsoll_a_, fsoll_b_, fsoll_c_, time_s_;
  std::vector<FrameIds> frame_ids_;
};

}  // namespace mint::sim
