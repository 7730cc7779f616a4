// The controller simulator's delays, counted as sim_kuka counts them: the correction of the reply
// to packet j shows in the RSol of packet j + setpoint_delay_cycles and in the RIst of packet
// j + delay_cycles (docs/rsi.md). One cycle more made the UDP loop overshoot where the offline
// loop, whose in-flight compensation assumes the same delay, did not.
#include "rsi_sim/correction_integrator.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using mint::rsi_sim::CorrectionIntegrator;

// Plays the controller's order of events (commit the previous reply, then send the packet) for
// `packets` packets, with a 1 mm x increment in the reply to packet `moved`; returns RIst.x and
// RSol.x of each packet.
struct Seen {
  std::vector<double> rist_x, rsol_x;
};
Seen play(CorrectionIntegrator& c, int packets, int moved) {
  Seen s;
  for (int n = 0; n < packets; ++n) {
    if (n > 0) {
      mint::sdk::Pose inc = mint::sdk::Pose::Identity();
      if (n - 1 == moved) inc.translation().x() = 1.0;
      c.commit_cycle(inc);
    }
    s.rist_x.push_back(c.executed().translation().x());
    s.rsol_x.push_back(c.setpoint().translation().x());
  }
  return s;
}

}  // namespace

TEST(CorrectionIntegrator, AReplysCorrectionShowsExactlyTheConfiguredNumberOfPacketsLater) {
  for (int delay = 1; delay <= 4; ++delay) {
    for (int setpoint_delay = 1; setpoint_delay <= delay; ++setpoint_delay) {
      CorrectionIntegrator c(delay, setpoint_delay);
      const int moved = 5;
      const Seen s = play(c, 20, moved);
      for (int n = 0; n < 20; ++n) {
        EXPECT_EQ(s.rist_x[static_cast<std::size_t>(n)], n >= moved + delay ? 1.0 : 0.0)
            << "RIst of packet " << n << ", delay " << delay;
        EXPECT_EQ(s.rsol_x[static_cast<std::size_t>(n)], n >= moved + setpoint_delay ? 1.0 : 0.0)
            << "RSol of packet " << n << ", setpoint delay " << setpoint_delay;
      }
    }
  }
}

// With a servo lag, RIst starts to move in the same packet as without one and approaches the
// setpoint by the servo's fraction each cycle: 1 - (1 - alpha)^(k+1) after k cycles.
TEST(CorrectionIntegrator, TheServoLagStartsWhenTheDelayEnds) {
  const double alpha = 0.5;
  CorrectionIntegrator c(2, 1, alpha);
  const Seen s = play(c, 12, 3);
  for (int n = 0; n < 5; ++n) EXPECT_EQ(s.rist_x[static_cast<std::size_t>(n)], 0.0) << n;
  double remaining = 1.0;
  for (int n = 5; n < 12; ++n) {
    remaining *= 1.0 - alpha;
    EXPECT_NEAR(s.rist_x[static_cast<std::size_t>(n)], 1.0 - remaining, 1e-12) << n;
  }
}
