#include "world_block.hpp"

#include <mint/plane_math/tilt.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/pose_params.hpp>

#include <cctype>
#include <string>

namespace mint::sim {

namespace {

// `NAME: { xyz_mm, abc_deg }` (F_H_frame), or `NAME: { frame: { xyz_mm, abc_deg }, drill_point_mm: [x, y] }`
// (the frame through a YAML alias of a module's mount, and that module's drilling point).
ReportFrame read_report_frame(const sdk::Params& frames, const std::string& name) {
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      frames.fail(name, "frame names may use letters, digits, '_' and '-' only (got '" + name + "')");
  const sdk::Params f = frames.child(name);
  if (!f.is_map()) frames.fail(name, "expected { xyz_mm, abc_deg } or { frame: { xyz_mm, abc_deg }, drill_point_mm }");
  if (!f.has("frame") && !f.has("drill_point_mm")) return {name, sdk::pose_from_params(f)};
  f.reject_unknown_keys({"frame", "drill_point_mm"});
  ReportFrame r{name, sdk::pose_from_params(f.child("frame"))};
  if (f.has("drill_point_mm")) {
    const auto d = f.numbers<2>("drill_point_mm");
    r.drill_point_mm = sdk::Vec3(d[0], d[1], 0.0);
  }
  return r;
}

}  // namespace

WorldBlock read_world_block(const sdk::Params& world, std::uint64_t seed, std::string_view pose_key,
                            const std::vector<std::string_view>& more_keys) {
  std::vector<std::string_view> keys{pose_key, "pattern",      "actuation_noise_deg", "stop_at_pattern_end",
                                     "time",   "ipoc_unit_ms", "report_frames"};
  keys.insert(keys.end(), more_keys.begin(), more_keys.end());
  world.reject_unknown_keys(keys);
  const sdk::Pose origin = sdk::pose_from_params(world.child(pose_key));
  std::optional<PlanePattern> pattern;
  if (world.has("pattern")) pattern = PlanePattern::load(world.file_path("pattern"));
  const double noise_deg = world.number_in("actuation_noise_deg", 0.0, 10.0);
  WorldBlock b;
  b.stop_at_pattern_end = world.boolean("stop_at_pattern_end");
  b.time = world.choice("time", {"stamp", "ipoc"}) == 0 ? TimeSource::stamp : TimeSource::ipoc;
  if (world.has("ipoc_unit_ms")) {
    if (b.time != TimeSource::ipoc)
      world.fail("ipoc_unit_ms", "only the IPOC clock uses it: add time: ipoc or remove it");
  }
  b.ipoc_unit_ns = static_cast<std::int64_t>(world.number_in("ipoc_unit_ms", 0.001, 1000.0) * 1e6);
  if (world.has("report_frames")) {
    const sdk::Params frames = world.child("report_frames");
    if (!frames.is_map()) frames.fail("", "expected a map { NAME: { xyz_mm, abc_deg } } (F_H_frame)");
    for (const std::string& name : frames.keys()) b.report_frames.push_back(read_report_frame(frames, name));
  }
  b.motion.emplace(origin, std::move(pattern), sdk::deg2rad(noise_deg), seed);
  return b;
}

sdk::TimeNs WorldClock::advance(sdk::TimeNs stamp_ns, std::uint64_t ipoc) noexcept {
  sdk::TimeNs t = now_ns_;
  if (source_ == TimeSource::stamp) {
    if (!started_) stamp0_ = stamp_ns;
    t = stamp_ns - stamp0_;
  } else {
    if (!started_ || ipoc < last_ipoc_) {
      // The first state is t = 0; an IPOC that goes back is a new RSI session (the robot
      // interface drops reordered packets): its time continues from where the last one was.
      base_ns_ = now_ns_;
      ipoc0_ = ipoc;
    } else if (first_step_ == 0 && ipoc > last_ipoc_) {
      first_step_ = ipoc - last_ipoc_;
    }
    last_ipoc_ = ipoc;
    t = base_ns_ + static_cast<sdk::TimeNs>(ipoc - ipoc0_) * ipoc_unit_ns_;
  }
  started_ = true;
  if (t > now_ns_) now_ns_ = t;
  return now_ns_;
}

// The operations and their order are those of the perpendicularity module's former write_truth
// (so the recorded truth is bit-identical to the runs before the world was a plugin).
FrameTruth frame_truth(const sdk::Pose& fist, const sdk::Pose& flange_T_frame, const sdk::Pose& plane) noexcept {
  const sdk::Pose frame = fist * flange_T_frame;
  const sdk::Vec3 n = frame.linear().transpose() * plane.linear().col(2);
  const auto tilt = plane_math::tilt_from_normal(n.normalized());
  const sdk::KukaPose k = sdk::kuka_from_pose(frame);
  return {sdk::rad2deg(tilt.rx_rad), sdk::rad2deg(tilt.ry_rad), k.a_deg, k.b_deg, k.c_deg};
}

FrameTruth frame_truth_on_surface(const sdk::Pose& fist, const ReportFrame& frame,
                                  const sdk::Vec3& hit_normal_in_base) noexcept {
  const sdk::Pose f = fist * frame.flange_T_frame;
  const sdk::KukaPose k = sdk::kuka_from_pose(f);
  if (!hit_normal_in_base.allFinite()) return {sdk::kNaN, sdk::kNaN, k.a_deg, k.b_deg, k.c_deg};
  const auto tilt = plane_math::tilt_from_normal((f.linear().transpose() * hit_normal_in_base).normalized());
  return {sdk::rad2deg(tilt.rx_rad), sdk::rad2deg(tilt.ry_rad), k.a_deg, k.b_deg, k.c_deg};
}

WorldChannels::WorldChannels(sdk::Channels& channels, std::string_view instance, const std::vector<ReportFrame>& frames)
    : channels_(channels), frames_(frames) {
  const std::string prefix(instance);
  auto add = [&](const std::string& signal) { return channels.add(prefix + "." + signal); };
  plane_a_ = add("plane_a_deg");
  plane_b_ = add("plane_b_deg");
  plane_c_ = add("plane_c_deg");
  pattern_a_ = add("pattern_a_deg");
  pattern_b_ = add("pattern_b_deg");
  pattern_c_ = add("pattern_c_deg");
  pattern_segment_ = add("pattern_segment");
  flange_x_ = add("flange_x_mm");
  flange_y_ = add("flange_y_mm");
  flange_z_ = add("flange_z_mm");
  flange_a_ = add("flange_a_deg");
  flange_b_ = add("flange_b_deg");
  flange_c_ = add("flange_c_deg");
  fsoll_a_ = add("fsoll_a_deg");
  fsoll_b_ = add("fsoll_b_deg");
  fsoll_c_ = add("fsoll_c_deg");
  time_s_ = add("time_s");
  for (const ReportFrame& f : frames)
    frame_ids_.push_back({add(f.name + ".true_rx_deg"), add(f.name + ".true_ry_deg"), add(f.name + ".a_deg"),
                          add(f.name + ".b_deg"), add(f.name + ".c_deg")});
}

void WorldChannels::publish(const PlaneMotion& motion, sdk::TimeNs now_ns, const sdk::Pose& plane,
                            const sdk::Pose& fist, const sdk::Pose& fsoll) noexcept {
  const sdk::KukaPose p = sdk::kuka_from_pose(plane);
  channels_.set(plane_a_, p.a_deg);
  channels_.set(plane_b_, p.b_deg);
  channels_.set(plane_c_, p.c_deg);
  const sdk::Vec3 rel = sdk::abc_rad_from_rotation(motion.commanded_relative_at(now_ns));
  channels_.set(pattern_a_, sdk::rad2deg(rel.x()));
  channels_.set(pattern_b_, sdk::rad2deg(rel.y()));
  channels_.set(pattern_c_, sdk::rad2deg(rel.z()));
  const auto& pattern = motion.pattern();
  channels_.set(pattern_segment_, pattern ? static_cast<double>(pattern->phase_at(now_ns).to) : 0.0);
  const sdk::KukaPose f = sdk::kuka_from_pose(fist);
  channels_.set(flange_x_, f.x_mm);
  channels_.set(flange_y_, f.y_mm);
  channels_.set(flange_z_, f.z_mm);
  channels_.set(flange_a_, f.a_deg);
  channels_.set(flange_b_, f.b_deg);
  channels_.set(flange_c_, f.c_deg);
  const sdk::KukaPose s = sdk::kuka_from_pose(fsoll);
  channels_.set(fsoll_a_, s.a_deg);
  channels_.set(fsoll_b_, s.b_deg);
  channels_.set(fsoll_c_, s.c_deg);
  channels_.set(time_s_, static_cast<double>(now_ns) * 1e-9);
}

void WorldChannels::publish_truth(std::size_t i, const FrameTruth& t) noexcept {
  channels_.set(frame_ids_[i].true_rx, t.true_rx_deg);
  channels_.set(frame_ids_[i].true_ry, t.true_ry_deg);
  channels_.set(frame_ids_[i].a, t.a_deg);
  channels_.set(frame_ids_[i].b, t.b_deg);
  channels_.set(frame_ids_[i].c, t.c_deg);
}

}  // namespace mint::sim
