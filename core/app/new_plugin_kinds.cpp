#include "new_plugin_kinds.hpp"

namespace mint::app {

namespace {

constexpr const char* kFilterSource =
    R"mint(// @NAME@: <what this filter does to the distances>. The skeleton is a first-order low-pass
// per channel (exponential smoothing with time constant tau_ms), started from the first valid
// sample so that a steady signal comes out unchanged.
#include <mint/sdk/filter.hpp>
#include <mint/sdk/plugin.hpp>

#include <array>
#include <cmath>

namespace @NAME@ {

using namespace mint::sdk;

class @CLASS@ final : public Filter {
 public:
  // Every parameter is declared here: the host refuses any other key before creating the plugin.
  static constexpr ParamSpec kParams[] = {
      {"tau_ms", ParamType::number, false, "ms", "20", "time constant of the low-pass", 0.0, 10000.0},
  };

  explicit @CLASS@(const CreateContext& ctx) : tau_s_(ctx.params.number("tau_ms") * 1e-3) {}

 protected:
  Result on_prepare(std::size_t channels, double period_s) override {
    if (channels == 0 || channels > kMaxSensors || !(period_s > 0.0) || !std::isfinite(period_s))
      return Result::invalid_input;
    channels_ = channels;
    alpha_ = tau_s_ > 0.0 ? 1.0 - std::exp(-period_s / tau_s_) : 1.0;
    on_reset();
    return Result::ok;
  }

  // The cycle: no allocation, no lock, no exception.
  Result on_update(std::span<const DistanceSample> in, std::span<DistanceSample> out) override {
    if (channels_ == 0 || in.size() != channels_ || out.size() != channels_) {
      for (auto& o : out) o = DistanceSample{kNaN, kNaN, 0, Validity::fault};
      return Result::not_configured;
    }
    for (std::size_t i = 0; i < channels_; ++i) {
      const DistanceSample& s = in[i];
      if (!s.valid() || !std::isfinite(s.distance_mm)) {
        // Never invent a value: an invalid input comes out invalid (the state is kept).
        out[i] = DistanceSample{kNaN, kNaN, s.stamp_ns, s.valid() ? Validity::fault : s.status};
        continue;
      }
      state_[i] = started_[i] ? state_[i] + alpha_ * (s.distance_mm - state_[i]) : s.distance_mm;
      started_[i] = true;
      const double var = std::isfinite(s.variance_mm2) ? s.variance_mm2 * alpha_ / (2.0 - alpha_) : 0.0;
      out[i] = DistanceSample{state_[i], var, s.stamp_ns, Validity::valid};
    }
    return Result::ok;
  }

  void on_reset() override {
    state_.fill(0.0);
    started_.fill(false);
  }

 private:
  double tau_s_;
  double alpha_ = 1.0;
  std::size_t channels_ = 0;
  std::array<double, kMaxSensors> state_{};
  std::array<bool, kMaxSensors> started_{};
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: what the filter does>")
)mint";

constexpr const char* kFilterTest =
    R"mint(// The SDK's filter contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/testkit/filter_contract.hpp>
#include <mint/testkit/local_host.hpp>

#include <gtest/gtest.h>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheFilterContract) {
  mint::testkit::LocalHost host;
  auto f = host.make<mint::sdk::Filter>(*mint_plugin_info(), "{tau_ms: 20}", "f");
  ASSERT_TRUE(f);
  mint::testkit::expect_filter_contract(*f);
}
)mint";

constexpr const char* kEstimatorSource =
    R"mint(// @NAME@: <how this estimator finds the plane>. The skeleton is the plane through the spots of
// the first three beams, with mint's theta convention (n = Ry(ry) * Rx(rx) * e_z; mint's
// docs/conventions.md §Tilt angles).
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/plugin.hpp>

#include <array>
#include <cmath>
#include <string>

namespace @NAME@ {

using namespace mint::sdk;

class @CLASS@ final : public Estimator {
 public:
  // Every parameter is declared here (none yet): the host refuses any key not declared.
  explicit @CLASS@(const CreateContext& /*ctx*/) {}

 protected:
  Result on_set_geometry(std::span<const Beam> beams, std::string* why) override {
    count_ = 0;
    if (beams.size() < 3 || beams.size() > kMaxSensors) {
      if (why) *why = "needs 3 to " + std::to_string(kMaxSensors) + " beams, got " + std::to_string(beams.size());
      return Result::invalid_input;
    }
    // Spots collinear at two stand-offs: they are collinear at every stand-off (one plane).
    for (const double d : {50.0, 150.0}) {
      const Vec3 n = (beams[1].point_at(d) - beams[0].point_at(d)).cross(beams[2].point_at(d) - beams[0].point_at(d));
      if (n.norm() < 1e-9) {
        if (why) *why = "the first three beams lie in one plane: their spots are collinear";
        return Result::degenerate;
      }
    }
    for (std::size_t i = 0; i < beams.size(); ++i) beams_[i] = beams[i];
    count_ = beams.size();
    return Result::ok;
  }

  // The cycle: no allocation, no lock, no exception.
  Result on_estimate(std::span<const double> d, PlaneEstimate& out) override {
    out.valid = false;
    if (count_ == 0) return Result::not_configured;
    if (d.size() != count_) return Result::invalid_input;
    for (const double x : d)
      if (!std::isfinite(x)) return Result::invalid_input;
    const Vec3 a = beams_[0].point_at(d[0]), b = beams_[1].point_at(d[1]), c = beams_[2].point_at(d[2]);
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) return Result::degenerate;
    n.normalize();
    if (n.dot(beams_[0].direction) < 0.0) n = -n;  // away from the module
    // Plane frame at A: z = normal, x = AB projected onto the plane.
    Vec3 x = (b - a) - (b - a).dot(n) * n;
    if (x.norm() < 1e-12) return Result::degenerate;
    x.normalize();
    out.origin_mm = a;
    out.normal = n;
    out.R.col(0) = x;
    out.R.col(1) = n.cross(x);
    out.R.col(2) = n;
    out.theta_rx_rad = std::atan2(-n.y(), std::sqrt(n.x() * n.x() + n.z() * n.z()));
    out.theta_ry_rad = std::atan2(n.x(), n.z());
    out.quality = kNaN;
    out.valid = true;
    return Result::ok;
  }

 private:
  std::array<Beam, kMaxSensors> beams_{};
  std::size_t count_ = 0;
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: how it estimates the plane>")
)mint";

constexpr const char* kEstimatorTest =
    R"mint(// The SDK's estimator contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/testkit/estimator_contract.hpp>
#include <mint/testkit/local_host.hpp>

#include <gtest/gtest.h>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheEstimatorContract) {
  mint::testkit::LocalHost host;
  auto e = host.make<mint::sdk::Estimator>(*mint_plugin_info(), "{}", "e");
  ASSERT_TRUE(e);
  mint::testkit::expect_estimator_contract(*e, mint::testkit::orthogonal_layout(20, 20));
}
)mint";

constexpr const char* kCompensatorSource =
    R"mint(// @NAME@: <the control law>. The skeleton is a proportional law, u = gain * error, limited to
// max_step_deg and to the robot's own per-cycle limit when that is smaller.
#include <mint/sdk/compensator.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/plugin.hpp>

#include <algorithm>
#include <cmath>

namespace @NAME@ {

using namespace mint::sdk;

class @CLASS@ final : public Compensator {
 public:
  // Every parameter is declared here: the host refuses any other key before creating the plugin.
  // The per-cycle limit is required: no silent default for a safety limit.
  static constexpr ParamSpec kParams[] = {
      {"gain", ParamType::number, false, "", "0.5", "proportional gain", 0.0, 1.0},
      {"max_step_deg", ParamType::number, true, "deg", nullptr, "largest increment per cycle", 0.0, 10.0},
  };

  explicit @CLASS@(const CreateContext& ctx)
      : gain_(ctx.params.number("gain")), max_step_rad_(deg2rad(ctx.params.number("max_step_deg"))) {}

 protected:
  // The cycle: no allocation, no lock, no exception.
  Result on_compensate(const CompensatorInput& in, Vec3& u) override {
    u.setZero();
    if (!in.measurement_valid) return Result::ok;  // hold
    if (!in.error_rad.allFinite() || !in.measured_error_rad.allFinite()) return Result::invalid_input;
    u = gain_ * in.error_rad;
    double limit = max_step_rad_;
    if (in.max_step_rad > 0.0) limit = std::min(limit, in.max_step_rad);
    const double norm = u.norm();
    if (norm > limit) u *= limit / norm;
    return Result::ok;
  }
  void on_reset() override {}

 private:
  double gain_;
  double max_step_rad_;
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: the control law>")
)mint";

constexpr const char* kCompensatorTest =
    R"mint(// The SDK's compensator contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/sdk/geometry.hpp>
#include <mint/testkit/compensator_contract.hpp>
#include <mint/testkit/local_host.hpp>

#include <gtest/gtest.h>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheCompensatorContract) {
  mint::testkit::LocalHost host;
  auto c = host.make<mint::sdk::Compensator>(*mint_plugin_info(), "{max_step_deg: 0.1}", "c");
  ASSERT_TRUE(c);
  mint::testkit::expect_compensator_contract(*c, mint::sdk::deg2rad(0.1));
}
)mint";

constexpr const char* kRobotSource =
    R"mint(// @NAME@: <which robot or controller, over what>. The skeleton is a robot that holds still and
// applies every accepted increment to its setpoint at once (FIST = FSOLL): replace receive() and
// send() with the controller's protocol.
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/robot.hpp>

#include <cmath>
#include <cstdint>

namespace @NAME@ {

using namespace mint::sdk;

class @CLASS@ final : public RobotInterface {
 public:
  // Every parameter is declared here: the host refuses any other key before creating the plugin.
  // The robot's own per-cycle limits are required: no silent default for a safety limit.
  static constexpr ParamSpec kParams[] = {
      {"max_step_rotation_deg", ParamType::number, true, "deg", nullptr, "the controller's per-cycle rotation limit", 0.0, 10.0},
      {"max_step_translation_mm", ParamType::number, true, "mm", nullptr, "the controller's per-cycle translation limit", 0.0, 100.0},
      {"transport_delay_cycles", ParamType::integer, false, "cycles", "0", "cycles until an increment shows in FSOLL", 0, 16},
  };

  explicit @CLASS@(const CreateContext& ctx) {
    limits_.max_step_rotation_rad = deg2rad(ctx.params.number("max_step_rotation_deg"));
    limits_.max_step_translation_mm = ctx.params.number("max_step_translation_mm");
    limits_.transport_delay_cycles = static_cast<int>(ctx.params.integer("transport_delay_cycles"));
  }

  RobotLimits limits() const noexcept override { return limits_; }

 protected:
  Result on_activate() override {
    stopped_ = false;
    return Result::ok;
  }

  // The cycle: no allocation, no lock, no exception.
  Result on_receive(TimeNs /*timeout_ns*/, RobotState& out) override {
    out.ipoc = ++ipoc_;
    out.stamp_ns = static_cast<TimeNs>(ipoc_) * 12'000'000;
    out.fsoll = setpoint_;
    out.fist = setpoint_;
    out.valid = true;
    return stopped_ ? Result::stopped : Result::ok;
  }

  Result on_send(const Correction& c) override {
    if (stopped_) return Result::stopped;
    if (!c.delta.matrix().allFinite() || std::abs(c.delta.linear().determinant() - 1.0) > 1e-6)
      return Result::invalid_input;
    setpoint_ = rigid(setpoint_ * c.delta);
    return Result::ok;
  }

  Result on_stop() override {
    stopped_ = true;
    return Result::ok;
  }

 private:
  RobotLimits limits_{};
  Pose setpoint_ = Pose::Identity();
  std::uint64_t ipoc_ = 0;
  bool stopped_ = false;
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: which robot, over what>")
)mint";

constexpr const char* kRobotTest =
    R"mint(// The SDK's robot contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/robot_contract.hpp>

#include <gtest/gtest.h>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheRobotContract) {
  mint::testkit::LocalHost host;
  auto r = host.make<mint::sdk::RobotInterface>(
      *mint_plugin_info(), "{max_step_rotation_deg: 0.5, max_step_translation_mm: 8}", "robot");
  ASSERT_TRUE(r);
  mint::testkit::check_robot_contract(*r);
}
)mint";

constexpr const char* kWorldSource =
    R"mint(// @NAME@: <which simulated surroundings>. The skeleton is a fixed plane at a given distance along
// BASE z, facing away from the robot: it offers it to `source: sim` sensors as the service
// "sim_world" and follows the flange pose the robot reports.
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>

#include <cmath>

namespace @NAME@ {

using namespace mint::sdk;

class @CLASS@ final : public World, public SimWorld {
 public:
  // Every parameter is declared here: the host refuses any other key before creating the plugin.
  static constexpr ParamSpec kParams[] = {
      {"plane_z_mm", ParamType::number, false, "mm", "700", "the plane's height along BASE z", -1e5, 1e5},
  };

  explicit @CLASS@(const CreateContext& ctx) {
    plane_.translation().z() = ctx.params.number("plane_z_mm");
    ctx.services.add(SimWorld::kServiceName, static_cast<SimWorld*>(this));  // for `source: sim`
  }

  // SimWorld: the true distance along a beam given in the flange frame; NaN when it misses.
  double cast_beam_mm(const Beam& b) const noexcept override {
    const Vec3 o = flange_ * b.origin_mm, d = flange_.linear() * b.direction.normalized();
    const double c = d.z();
    if (std::abs(c) < 1e-9) return kNaN;
    const double s = (plane_.translation().z() - o.z()) / c;
    return s >= 0.0 ? s : kNaN;
  }
  Pose true_flange_in_base() const noexcept override { return flange_; }
  Pose plane_in_base() const noexcept override { return plane_; }
  TimeNs sim_time_ns() const noexcept override { return now_ns_; }

 protected:
  // The cycle, right after the robot's receive(): no allocation, no lock, no exception.
  Result on_advance(const RobotState& robot) override {
    if (robot.fist.matrix().allFinite()) flange_ = robot.fist;
    if (robot.stamp_ns > now_ns_) now_ns_ = robot.stamp_ns;
    return Result::ok;  // Result::stopped ends the run
  }

 private:
  Pose plane_ = Pose::Identity();
  Pose flange_ = Pose::Identity();
  TimeNs now_ns_ = 0;
};

}  // namespace @NAME@

MINT_PLUGIN(@NAME@::@CLASS@, "@NAME@", "0.1.0", "<one line: which simulated world>")
)mint";

constexpr const char* kWorldTest =
    R"mint(// The SDK's world contract against @NAME@ (compiled into this test: no loader needed).
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/world_contract.hpp>

#include <gtest/gtest.h>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(@CLASS@, MeetsTheWorldContract) {
  mint::testkit::LocalHost host;
  auto w = host.make<mint::sdk::World>(*mint_plugin_info(), "{plane_z_mm: 700}", "world");
  ASSERT_TRUE(w);
  mint::testkit::check_world_contract(*w, host.services);
}
)mint";

// One README for the four kinds: what the skeleton is, how to build and check it.
#define MINT_KIND_README(KIND, PARAMS, CHECK_ARGS, USE)                                           \
  "# @NAME@ — <what it does>\n\nA mint " KIND " plugin (`mint new-plugin " KIND                   \
  " @NAME@`). The "                                                                               \
  "skeleton passes the SDK's " KIND                                                               \
  " contract as written; README and source say `<...>` where "                                    \
  "your figures and reasoning go.\n\n## Parameters\n| key | type | unit | required | meaning |\n" \
  "|---|---|---|---|---|\n" PARAMS                                                                \
  "\n## Build, check, use\n```sh\n"                                                               \
  "cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/mint && cmake --build build\n"                    \
  "(cd build && ctest)                                  # the SDK's " KIND                        \
  " contract\n"                                                                                   \
  "mint plugin-check build/mint_" KIND "_@NAME@.so" CHECK_ARGS                                    \
  "\n"                                                                                            \
  "MINT_PLUGIN_PATH=$PWD/build mint plugins\n```\nIn a config: " USE "\n"

constexpr PluginTemplate kFilter{
    kFilterSource, kFilterTest,
    MINT_KIND_README("filter", "| `tau_ms` | number 0..10000 | ms | no (20) | time constant of the low-pass |\n", "",
                     "`modules[0].params.filter: { plugin: @NAME@, params: { tau_ms: 20 } }`.")};
constexpr PluginTemplate kEstimator{
    kEstimatorSource, kEstimatorTest,
    MINT_KIND_README("estimator", "| (none) | | | | |\n", "",
                     "`modules[0].params.estimator: { plugin: @NAME@ }` (or in `shadow_estimators:`).")};
constexpr PluginTemplate kCompensator{
    kCompensatorSource, kCompensatorTest,
    MINT_KIND_README("compensator",
                     "| `gain` | number 0..1 | | no (0.5) | proportional gain |\n"
                     "| `max_step_deg` | number 0..10 | deg | yes | largest increment per cycle |\n",
                     " --params '{max_step_deg: 0.1}'",
                     "`modules[0].params.compensator: { plugin: @NAME@, params: { max_step_deg: 0.1 } }`.")};
constexpr PluginTemplate kRobot{
    kRobotSource, kRobotTest,
    MINT_KIND_README(
        "robot",
        "| `max_step_rotation_deg` | number 0..10 | deg | yes | the controller's per-cycle rotation limit |\n"
        "| `max_step_translation_mm` | number 0..100 | mm | yes | the controller's per-cycle translation limit |\n"
        "| `transport_delay_cycles` | integer 0..16 | cycles | no (0) | until an increment shows in FSOLL |\n",
        " --params '{max_step_rotation_deg: 0.5, max_step_translation_mm: 8}'",
        "`robot: { plugin: @NAME@, params: { max_step_rotation_deg: 0.5, max_step_translation_mm: 8 } }`.")};

constexpr PluginTemplate kWorld{
    kWorldSource, kWorldTest,
    MINT_KIND_README("world", "| `plane_z_mm` | number | mm | no (700) | the plane's height along BASE z |\n", "",
                     "`world: { plugin: @NAME@, params: { plane_z_mm: 700 } }` (created before the robot).")};

#undef MINT_KIND_README

}  // namespace

const PluginTemplate* kind_template(std::string_view kind) {
  if (kind == "filter") return &kFilter;
  if (kind == "estimator") return &kEstimator;
  if (kind == "compensator") return &kCompensator;
  if (kind == "robot") return &kRobot;
  if (kind == "world") return &kWorld;
  return nullptr;
}

}  // namespace mint::app
