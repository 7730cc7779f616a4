// The sensor contract kit can fail: each sensor below breaks its declared datasheet in one way
// and fails the check that covers it, and only that one, while the honest model passes them all.
// The sensors are classes of this file, created with LocalHost::make_class (no plugin record).
#include <mint/alloc_counter.hpp>
#include <mint/sensor_model/datasheet_sensor.hpp>
#include <mint/testkit/gtest_report.hpp>
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/sensor_checks.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace mint;
using sensor_model::DeviceDescription;
using sensor_model::OutputKind;

// A precise laser, 30..300 mm, 4-20 mA: noise 10 um, linearity 20 um, 5 ms time constant.
constexpr DeviceDescription kPrecise{
    .model = "precise",
    .datasheet = {30.0, 300.0, 0.005, 0.01, 0.02, 5.0},
    .default_output = OutputKind::current,
    .supports_voltage = false,
    .supports_current = true,
};
// The same device, ten times slower.
constexpr DeviceDescription kSlow{
    .model = "slow",
    .datasheet = {30.0, 300.0, 0.005, 0.01, 0.02, 50.0},
    .default_output = OutputKind::current,
    .supports_voltage = false,
    .supports_current = true,
};

class Honest : public sensor_model::DatasheetSensor {
 public:
  static constexpr const auto& kParams = sensor_model::kDatasheetSensorParams;
  explicit Honest(const sdk::CreateContext& ctx, const DeviceDescription& d = kPrecise) : DatasheetSensor(ctx, d) {}
};

// Reads 2.5 mm long: within its range, valid, and wrong.
class Offset final : public Honest {
 public:
  using Honest::Honest;

 protected:
  sdk::Result on_sample(sdk::TimeNs now, sdk::DistanceSample& out) override {
    const sdk::Result r = Honest::on_sample(now, out);
    if (out.valid()) out.distance_mm += 2.5;
    return r;
  }
};

// Declares half the noise it has.
class TwiceTheNoise final : public Honest {
 public:
  using Honest::Honest;
  sdk::SensorSpec spec() const noexcept override {
    sdk::SensorSpec s = Honest::spec();
    s.noise_std_mm /= 2.0;
    return s;
  }
};

// Declares a 5 ms response and has a 50 ms one.
class WrongResponseTime final : public Honest {
 public:
  explicit WrongResponseTime(const sdk::CreateContext& ctx) : Honest(ctx, kSlow) {}
  sdk::SensorSpec spec() const noexcept override {
    sdk::SensorSpec s = Honest::spec();
    s.response_time_ms = 5.0;
    return s;
  }
};

// Declares 0-20 mA over its range and decodes 4-20 mA.
class WrongCurrentScaling final : public Honest {
 public:
  using Honest::Honest;
  sdk::SensorSpec spec() const noexcept override {
    sdk::SensorSpec s = Honest::spec();
    s.signal_at_near = 0.0;
    return s;
  }
};

template <class Sensor>
testkit::CheckReport run_kit() {
  testkit::LocalHost host;
  testkit::SensorContractOptions opt;
  opt.services = &host.services;
  opt.allocations = testkit::alloc_counter_probe();
  int n = 0;
  return testkit::sensor_checks(
      [&](const std::string& source) {
        return host.make_class<Sensor>("{source: " + source + "}", "S" + std::to_string(n++));
      },
      opt);
}

std::vector<std::string> failed(const testkit::CheckReport& report) {
  std::vector<std::string> names;
  for (const auto& c : report)
    if (c.failed()) names.push_back(c.name);
  return names;
}

std::string messages(const testkit::CheckReport& report) {
  std::string text;
  for (const auto& c : report) text += c.name + ": " + c.message + "\n";
  return text;
}

constexpr const char* kBias = "bias and noise match spec() at 10, 50 and 90 % of the range";
constexpr const char* kStep = "a step through `source: sim` follows spec().response_time_ms";
constexpr const char* kStage = "wire signals decode through the declared output stage";

TEST(SensorKit, TheHonestModelPassesEveryCheckAndEachRuns) {
  const auto report = run_kit<Honest>();
  SCOPED_TRACE(messages(report));
  EXPECT_TRUE(failed(report).empty());
  EXPECT_EQ(testkit::count(report, testkit::CheckStatus::not_checked), 0u);
  EXPECT_EQ(report.size(), 10u);
}

TEST(SensorKit, AnOffsetOf2_5MmFailsTheBiasCheck) {
  const auto report = run_kit<Offset>();
  SCOPED_TRACE(messages(report));
  // Also the mid-range reading and the decoded wire signals are 2.5 mm off: three checks fail.
  EXPECT_EQ(failed(report),
            (std::vector<std::string>{"a mid-range target reads valid, near the truth, with status and time", kBias,
                                      kStage}));
}

TEST(SensorKit, TwiceTheDeclaredNoiseFailsTheNoiseCheck) {
  const auto report = run_kit<TwiceTheNoise>();
  SCOPED_TRACE(messages(report));
  EXPECT_EQ(failed(report), std::vector<std::string>{kBias});
  for (const auto& c : report) {
    if (c.name == kBias) {
      EXPECT_NE(c.message.find("scatter"), std::string::npos) << c.message;
    }
  }
}

TEST(SensorKit, AWrongResponseTimeFailsTheStepCheck) {
  const auto report = run_kit<WrongResponseTime>();
  SCOPED_TRACE(messages(report));
  EXPECT_EQ(failed(report), std::vector<std::string>{kStep});
}

TEST(SensorKit, AWrongCurrentScalingFailsTheOutputStageCheck) {
  const auto report = run_kit<WrongCurrentScaling>();
  SCOPED_TRACE(messages(report));
  EXPECT_EQ(failed(report), std::vector<std::string>{kStage});
}

TEST(SensorKit, WithoutServicesTheStepCheckSaysNotChecked) {
  testkit::LocalHost host;
  int n = 0;
  const auto report = testkit::sensor_checks([&](const std::string& source) {
    return host.make_class<Honest>("{source: " + source + "}", "S" + std::to_string(n++));
  });
  for (const auto& c : report) {
    if (c.name == kStep) {
      EXPECT_EQ(c.status, testkit::CheckStatus::not_checked);
    }
  }
  EXPECT_TRUE(failed(report).empty()) << messages(report);
}

}  // namespace
