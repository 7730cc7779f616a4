// The sensors' fault injection: what each kind does to a clean reading, and when.
#include <mint/sensor_model/fault_injection.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace mint;
using sensor_model::FaultInjector;

namespace {
constexpr sdk::TimeNs kPeriod = 12'000'000;

FaultInjector make(const std::string& yaml) { return FaultInjector(sdk::Params::parse(yaml, "<test>"), 500.0); }

std::string error_of(const std::string& yaml) {
  try {
    make(yaml);
  } catch (const sdk::ConfigError& e) {
    return e.what();
  }
  return "";
}

sdk::DistanceSample clean(std::int64_t k) {
  return {150.0 + 0.1 * static_cast<double>(k), 0.01, k * kPeriod, sdk::Validity::valid};
}
}  // namespace

TEST(FaultInjector, ActsOnlyInsideItsWindow) {
  auto inj = make("[{kind: dropout, at_s: 0.12, for_s: 0.024}]");  // ticks 10 and 11
  for (std::int64_t k = 0; k < 15; ++k) {
    auto s = clean(k);
    const auto r = inj.apply(k * kPeriod, s, sdk::Result::ok);
    const bool in = k == 10 || k == 11;
    EXPECT_EQ(s.status, in ? sdk::Validity::no_signal : sdk::Validity::valid) << k;
    EXPECT_EQ(r, in ? sdk::Result::no_data : sdk::Result::ok) << k;
  }
}

TEST(FaultInjector, ValueFaultsKeepAValidStatus) {
  auto nan = make("[{kind: nan, at_s: 0}]");
  auto inf = make("[{kind: inf, at_s: 0}]");
  auto oor = make("[{kind: out_of_range, at_s: 0}]");
  auto oor2 = make("[{kind: out_of_range, at_s: 0, value_mm: 5}]");
  auto jump = make("[{kind: jump, at_s: 0, value_mm: 8}]");
  auto s = clean(1);
  nan.apply(kPeriod, s, sdk::Result::ok);
  EXPECT_TRUE(std::isnan(s.distance_mm));
  EXPECT_EQ(s.status, sdk::Validity::valid);
  s = clean(1);
  inf.apply(kPeriod, s, sdk::Result::ok);
  EXPECT_TRUE(std::isinf(s.distance_mm));
  s = clean(1);
  oor.apply(kPeriod, s, sdk::Result::ok);
  EXPECT_EQ(s.distance_mm, 600.0);  // 100 mm beyond the far end
  s = clean(1);
  oor2.apply(kPeriod, s, sdk::Result::ok);
  EXPECT_EQ(s.distance_mm, 5.0);
  s = clean(1);
  jump.apply(kPeriod, s, sdk::Result::ok);
  EXPECT_DOUBLE_EQ(s.distance_mm, 150.1 + 8.0);
}

TEST(FaultInjector, StuckRepeatsTheLastCleanReadingFreshlyStampedStaleKeepsItsStamp) {
  auto stuck = make("[{kind: stuck, at_s: 0.036}]");  // from tick 3
  auto stale = make("[{kind: stale, at_s: 0.036}]");
  for (std::int64_t k = 0; k < 8; ++k) {
    auto a = clean(k), b = clean(k);
    stuck.apply(k * kPeriod, a, sdk::Result::ok);
    stale.apply(k * kPeriod, b, sdk::Result::ok);
    if (k < 3) continue;
    EXPECT_EQ(a.distance_mm, clean(2).distance_mm) << k;
    EXPECT_EQ(a.stamp_ns, k * kPeriod) << k;
    EXPECT_EQ(b.distance_mm, clean(2).distance_mm) << k;
    EXPECT_EQ(b.stamp_ns, 2 * kPeriod) << k;
  }
}

TEST(FaultInjector, ErrorAndThrow) {
  auto err = make("[{kind: error, at_s: 0}]");
  auto thr = make("[{kind: throw, at_s: 0}]");
  auto s = clean(0);
  EXPECT_EQ(err.apply(0, s, sdk::Result::ok), sdk::Result::fault);
  EXPECT_THROW(thr.apply(0, s, sdk::Result::ok), std::runtime_error);
}

TEST(FaultInjector, BadEntriesSayWhere) {
  EXPECT_NE(error_of("[{kind: melt, at_s: 1}]").find("[0].kind: unknown fault kind 'melt' (known: dropout, nan"),
            std::string::npos)
      << error_of("[{kind: melt, at_s: 1}]");
  EXPECT_NE(error_of("[{kind: nan}]").find("at_s"), std::string::npos);
  EXPECT_NE(error_of("[{kind: nan, at_s: 1, value_mm: 3}]").find("only out_of_range and jump take value_mm"),
            std::string::npos);
  EXPECT_NE(error_of("[{kind: stall, at_s: 1, bogus: 3}]").find("bogus: unknown key"), std::string::npos);
  EXPECT_NE(error_of("{kind: nan}").find("expected a list"), std::string::npos);
}
