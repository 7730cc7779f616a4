// sim_plane: the simulated world of the paper's experiment: a target plane carried by a second
// robot (origin pose, Fig. 8 pattern file, per-segment actuation noise), advanced every cycle
// from the state the robot reported (FIST, FSOLL, stamp or IPOC). It offers the service
// "sim_world" (sensors with source: sim cast their beams into it), records the plane, the
// pattern, the flange poses and the truth in the report frames, and may end the run at the
// pattern's end. It knows no robot plugin: sim_kuka and kuka_rsi (loopback) drive it alike.
// Curved targets: sim_surface (plugins/worlds/sim_surface), on the same TargetWorld.
#include "beam_cast.hpp"
#include "surface_world.hpp"

namespace {

using namespace mint;

class SimPlane final : public sim::TargetWorld {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"plane", sdk::ParamType::map, true, "", nullptr,
       "the plane's origin pose in BASE: { xyz_mm: [x, y, z], abc_deg: [a, b, c] }; plane z = the surface normal "
       "pointing away from the module"},
      sim::kPatternParam,
      sim::kActuationNoiseParam,
      sim::kStopAtPatternEndParam,
      sim::kTimeParam,
      sim::kIpocUnitParam,
      {"report_frames", sdk::ParamType::map, false, "", nullptr,
       "frames fixed to the flange to write the truth in: { NAME: { xyz_mm, abc_deg } } (F_H_frame, e.g. a "
       "module's mount); channels NAME.true_rx_deg, NAME.true_ry_deg, NAME.{a,b,c}_deg"},
  };

  explicit SimPlane(const sdk::CreateContext& ctx) : TargetWorld(ctx, sim::read_world_block(ctx.params, ctx.seed)) {}

  double cast_beam_mm(const sdk::Beam& beam_in_flange) const noexcept override {
    return sim::cast_beam_mm(fist(), beam_in_flange, target());
  }

 protected:
  // The plane's normal is the same everywhere: the truth needs no drilling point.
  sim::FrameTruth truth(const sdk::Pose& fist, const sim::ReportFrame& frame,
                        const sdk::Pose& plane) const noexcept override {
    return sim::frame_truth(fist, frame.flange_T_frame, plane);
  }
};

}  // namespace

MINT_PLUGIN(
    SimPlane, "sim_plane", "0.1.0",
    "Simulated target plane (origin pose, pattern file, actuation noise), advanced from the robot's reported pose")
