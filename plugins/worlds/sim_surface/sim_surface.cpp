// sim_surface: the simulated world with a curved target: a plane, a cylinder (a fuselage), a
// sphere, a torus (a doubly curved skin) or a real part's CAD mesh, carried by a second robot as
// sim_plane's plane is (origin pose, pattern, actuation noise). Beams are cast exactly on the
// analytic surfaces and by ray casting on a mesh. The truth it writes in a report frame is the
// surface normal where the frame's tool axis (through its drilling point) meets the surface.
#include "surface_block.hpp"
#include "surface_world.hpp"

#include <mint/sdk/geometry.hpp>

#include <spdlog/spdlog.h>

#include <memory>

namespace {

using namespace mint;

class SimSurface final : public sim::TargetWorld {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"origin", sdk::ParamType::map, true, "", nullptr,
       "the surface frame's origin pose in BASE: { xyz_mm: [x, y, z], abc_deg: [a, b, c] }; its z = the surface "
       "normal at the origin, pointing away from the module, into the part"},
      {"surface", sdk::ParamType::map, true, "", nullptr,
       "{ type: plane } | { type: cylinder, radius_mm, axis: x | y | [ux, uy, 0], convex } | { type: sphere, "
       "radius_mm, convex } | { type: torus, radius_mm: [R_x, R_y], convex } | { type: mesh, file } (STL, OBJ, PLY "
       "in mm, in the surface frame); convex: true by default"},
      sim::kPatternParam,
      sim::kActuationNoiseParam,
      sim::kStopAtPatternEndParam,
      sim::kTimeParam,
      sim::kIpocUnitParam,
      {"report_frames", sdk::ParamType::map, false, "", nullptr,
       "frames fixed to the flange to write the truth in: { NAME: { xyz_mm, abc_deg } } or { NAME: { frame: { "
       "xyz_mm, abc_deg }, drill_point_mm: [x, y] } }: the normal where the frame's z axis through the drilling "
       "point meets the surface; channels NAME.true_rx_deg, NAME.true_ry_deg, NAME.{a,b,c}_deg"},
  };

  explicit SimSurface(const sdk::CreateContext& ctx)
      : TargetWorld(ctx, sim::read_world_block(ctx.params, ctx.seed, "origin", {"surface"})),
        surface_(sim::read_surface_block(ctx.params.child("surface"))) {
    ctx.log.info("{}: {}", ctx.instance_name, surface_->describe());
  }

  double cast_beam_mm(const sdk::Beam& beam_in_flange) const noexcept override {
    return cast(beam_in_flange).distance_mm;
  }
  double cast_in_target_mm(const sdk::Beam& beam_in_target) const noexcept override {
    return surface_->cast(beam_in_target.origin_mm, beam_in_target.direction.normalized()).distance_mm;
  }
  sdk::Vec3 normal_at_beam(const sdk::Beam& beam_in_flange) const noexcept override {
    const sim::SurfaceHit hit = cast(beam_in_flange);
    return hit.hit() ? sdk::Vec3(target().linear() * hit.normal) : sdk::Vec3::Constant(sdk::kNaN);
  }

 protected:
  sim::FrameTruth truth(const sdk::Pose& fist, const sim::ReportFrame& frame,
                        const sdk::Pose& target) const noexcept override {
    const sdk::Pose f = fist * frame.flange_T_frame;
    const sdk::Vec3 o = target.inverse() * (f * frame.drill_point_mm);
    const sdk::Vec3 d = target.linear().transpose() * f.linear().col(2);
    const sim::SurfaceHit hit = surface_->cast(o, d);
    const sdk::Vec3 n = hit.hit() ? sdk::Vec3(target.linear() * hit.normal) : sdk::Vec3::Constant(sdk::kNaN);
    return sim::frame_truth_on_surface(fist, frame, n);
  }

 private:
  // The beam taken from the flange frame to the surface frame, and cast there.
  sim::SurfaceHit cast(const sdk::Beam& beam_in_flange) const noexcept {
    const sdk::Pose& T = target();
    const sdk::Vec3 o = T.inverse() * (fist() * beam_in_flange.origin_mm);
    const sdk::Vec3 d = T.linear().transpose() * (fist().linear() * beam_in_flange.direction.normalized());
    return surface_->cast(o, d);
  }

  std::unique_ptr<sim::Surface> surface_;
};

}  // namespace

MINT_PLUGIN(SimSurface, "sim_surface", "0.1.0",
            "Simulated curved target (plane, cylinder, sphere, torus or CAD mesh) carried by a pattern, advanced from "
            "the robot's reported pose")
