// A module that asks for anything: small, huge, exactly-zero, repeated and non-finite increments
// in all six degrees of freedom, drawn from its seed. The core's limits must tame every one of
// them (tests/core/limits_property_test.cpp).
#include <mint/sdk/module.hpp>

#include <cstdint>
#include <random>

namespace mint_fault_test {
using namespace mint;

class ChaosModule final : public sdk::Module {
 public:
  explicit ChaosModule(const sdk::CreateContext& ctx) : rng_(ctx.seed) {}

 protected:
  // A new request now and then (on average every 8 ticks), repeated in between, so a stream can
  // ramp up to its limits; a non-finite request lasts one tick.
  sdk::Result on_update(const sdk::CycleContext&, sdk::ModuleOutput& out) override {
    out.state = sdk::ModuleState::working;
    if (std::uniform_int_distribution<int>(0, 7)(rng_) == 0) draw();
    out.correction.delta = request_;
    if (std::uniform_int_distribution<int>(0, 99)(rng_) == 0)
      out.correction.delta.translation().z() = sdk::kNaN;  // garbage: the core must refuse it
    return sdk::Result::ok;
  }

 private:
  void draw() {
    const int kind = std::uniform_int_distribution<int>(0, 9)(rng_);
    request_ = sdk::Pose::Identity();
    if (kind == 9) return;                              // exactly zero: a hold
    const double rot_sigma = kind <= 5 ? 0.005 : 0.1;   // rad: ~0.3 deg or ~6 deg
    const double trans_sigma = kind <= 5 ? 3.0 : 50.0;  // mm
    std::normal_distribution<double> r(0.0, rot_sigma), t(0.0, trans_sigma);
    const sdk::Vec3 w(r(rng_), r(rng_), r(rng_));
    if (w.norm() > 0) request_.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    request_.translation() = sdk::Vec3(t(rng_), t(rng_), t(rng_));
  }

  std::mt19937_64 rng_;
  sdk::Pose request_ = sdk::Pose::Identity();
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::ChaosModule, "chaos", "0.0.1",
            "asks for random, huge, zero and non-finite increments (limits property test)")
