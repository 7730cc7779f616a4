// The live view's telemetry path (core/include/mint/core/telemetry.hpp): frames and their min/max,
// the frame store, the ring that drops and counts, the PlotJuggler datagrams, the threads'
// scheduling, the `live:` block; and the cycle-side push that does not allocate.
#include <mint/core/config.hpp>
#include <mint/core/realtime.hpp>
#include <mint/core/telemetry.hpp>
#include <mint/sdk/params.hpp>

#include <mint/alloc_counter.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <thread>

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

using namespace mint;
using mint::testing::AllocCounter;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

TEST(FrameBuilder, AFrameKeepsTheLastValueAndTheSpikesOfItsInterval) {
  core::FrameBuilder b(2, 0.04);  // 25 Hz
  const double rows[][2] = {{0.000, 1}, {0.012, 9}, {0.024, -3}, {0.036, 2}, {0.048, 5}};
  std::vector<int> closed;
  for (int i = 0; i < 5; ++i)
    if (b.add(rows[i])) closed.push_back(i);
  ASSERT_EQ(closed, std::vector<int>{4});  // the row at 0.048 s closes [0, 0.04)
  const core::Frame& f = b.frame();
  EXPECT_EQ(f.rows, 4u);
  EXPECT_DOUBLE_EQ(f.t, 0.036);
  EXPECT_EQ(f.last[1], 2);
  EXPECT_EQ(f.lo[1], -3);
  EXPECT_EQ(f.hi[1], 9);  // the spike between two frames is kept
  ASSERT_TRUE(b.flush());
  EXPECT_EQ(b.frame().rows, 1u);
  EXPECT_EQ(b.frame().last[1], 5);
  EXPECT_FALSE(b.flush());
}

TEST(FrameBuilder, NaNIsSkippedInMinMaxAndAnAllNaNColumnStaysNaN) {
  core::FrameBuilder b(3, 1.0);
  const double r1[] = {0.1, kNaN, kNaN}, r2[] = {0.2, 4, kNaN}, r3[] = {0.3, kNaN, kNaN};
  b.add(r1);
  b.add(r2);
  b.add(r3);
  ASSERT_TRUE(b.flush());
  EXPECT_TRUE(std::isnan(b.frame().last[1]));
  EXPECT_EQ(b.frame().lo[1], 4);
  EXPECT_EQ(b.frame().hi[1], 4);
  EXPECT_TRUE(std::isnan(b.frame().hi[2]));
}

TEST(FrameJson, IsStrictJsonWithNullForNaNAndInfinity) {
  core::Frame f;
  f.t = 1.5;
  f.rows = 3;
  f.last = {1.5, kNaN, INFINITY, -0.25};
  f.lo = {1.5, kNaN, 1, -1};
  f.hi = {1.5, kNaN, 1e300, 1e-300};
  const auto j = nlohmann::json::parse(core::frame_json(f));
  EXPECT_EQ(j["t"], 1.5);
  EXPECT_EQ(j["rows"], 3);
  EXPECT_TRUE(j["v"][1].is_null());
  EXPECT_TRUE(j["v"][2].is_null());
  EXPECT_EQ(j["v"][3], -0.25);
  EXPECT_EQ(j["hi"][2], 1e300);
}

TEST(FrameStore, AClientThatFellBehindSkipsToTheOldestKeptFrame) {
  core::FrameStore s(3);
  for (int i = 1; i <= 5; ++i) s.publish(std::to_string(i));
  std::uint64_t cursor = 0;
  auto b = s.next(cursor, std::chrono::milliseconds(0));
  EXPECT_EQ(b.frames, (std::vector<std::string>{"3", "4", "5"}));
  EXPECT_EQ(cursor, 5u);
  EXPECT_FALSE(b.ended);
  b = s.next(cursor, std::chrono::milliseconds(1));  // nothing new: waits, returns empty
  EXPECT_TRUE(b.frames.empty());
  s.end();
  b = s.next(cursor, std::chrono::milliseconds(1000));
  EXPECT_TRUE(b.ended);
}

TEST(PlotJuggler, EveryDatagramIsStrictJsonWithTAndOnlyNumbersAndAtMost1400Bytes) {
  std::vector<std::string> cols{"time_s"};
  core::Frame f;
  f.t = 12.345;
  f.last.push_back(f.t);
  for (int m = 0; m < 6; ++m)
    for (int c = 0; c < 40; ++c) {
      cols.push_back("mod" + std::to_string(m) + ".channel_with_a_long_name_" + std::to_string(c));
      f.last.push_back(c == 3 ? kNaN : c == 4 ? INFINITY : m * 1000.0 + c + 0.123456789);
    }
  cols.push_back("noprefix");
  f.last.push_back(7);
  const auto grams = core::plotjuggler_datagrams(cols, f);
  ASSERT_GT(grams.size(), 5u);  // 241 fields of ~45 bytes: split
  std::size_t fields = 0;
  for (const auto& g : grams) {
    EXPECT_LE(g.size(), 1400u);
    const auto j = nlohmann::json::parse(g);  // throws on invalid JSON
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["t"], 12.345);
    for (const auto& [k, v] : j.items()) {
      if (k == "t") continue;
      ASSERT_TRUE(v.is_object()) << k;
      for (const auto& [kk, vv] : v.items()) {
        EXPECT_TRUE(vv.is_number()) << k << "/" << kk;
        ++fields;
      }
    }
  }
  EXPECT_EQ(fields, 6u * 38u + 1u);  // NaN and infinity left out
  EXPECT_EQ(nlohmann::json::parse(grams.back())["noprefix"]["value"], 7);
}

TEST(LiveConfig, TheBlockIsReadAndItsErrorsAreLocated) {
  auto read = [](const std::string& yaml) {
    return core::read_live_config(sdk::Params::parse(yaml, "x.yaml").child("live"));
  };
  const auto c = read("live: { port: 8080, rate_hz: 10, max_clients: 2, plotjuggler: 127.0.0.1:9870 }");
  EXPECT_TRUE(c.dashboard);
  EXPECT_EQ(c.port, 8080);
  EXPECT_EQ(c.host, "127.0.0.1");
  EXPECT_EQ(c.rate_hz, 10);
  EXPECT_EQ(c.max_clients, 2);
  EXPECT_EQ(c.plotjuggler_host, "127.0.0.1");
  EXPECT_EQ(c.plotjuggler_port, 9870);
  const auto pj = read("live: { plotjuggler: 9870 }");
  EXPECT_FALSE(pj.dashboard);
  EXPECT_EQ(pj.plotjuggler_port, 9870);
  EXPECT_TRUE(pj.enabled());
  try {
    read("live:\n  port: 8080\n  plotjuggler: nowhere:port\n");
    FAIL();
  } catch (const sdk::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:3:16"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[HOST:]PORT"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read("live: { port: 70000 }"), sdk::ConfigError);
  EXPECT_THROW(read("live: { max_clients: 0 }"), sdk::ConfigError);
  EXPECT_THROW(read("live: { colour: red }"), sdk::ConfigError);
  EXPECT_EQ(core::parse_host_port("0.0.0.0:81", "h")->host, "0.0.0.0");
  EXPECT_EQ(core::parse_host_port("81", "h")->host, "h");
  EXPECT_FALSE(core::parse_host_port("host:", "h"));
  EXPECT_FALSE(core::parse_host_port("1:2:x", "h"));
}

namespace {
core::TelemetrySetup setup_without_server() {
  core::TelemetrySetup s;
  s.live.rate_hz = 25;
  s.ring_rows = 8;
  return s;
}
}  // namespace

TEST(Telemetry, AFullRingDropsAndCountsAndNeverWaits) {
  core::Telemetry t({"time_s", "core.cycle_us"}, setup_without_server());
  t.pause_for_testing(true);
  double row[2] = {0, 100};
  int accepted = 0;
  for (int i = 0; i < 20; ++i) {
    row[0] = i * 0.012;
    accepted += t.push(row) ? 1 : 0;
  }
  EXPECT_EQ(accepted, 8);
  EXPECT_EQ(t.dropped(), 12u);
  t.pause_for_testing(false);
  t.stop();
  EXPECT_EQ(t.rows(), 8u);
  EXPECT_GE(t.frames(), 2u);  // 8 rows over 84 ms: frames [0, 40) [40, 80) and the rest
  EXPECT_FALSE(t.push(row));  // after stop: dropped, counted
  EXPECT_EQ(t.dropped(), 13u);
}

TEST(NoAllocation, TelemetryPushIncludingDrops) {
  core::Telemetry t({"time_s", "a", "b"}, setup_without_server());
  t.pause_for_testing(true);
  double row[3] = {0, 1, 2};
  AllocCounter::start();
  for (int i = 0; i < 100; ++i) t.push(row);  // 8 in, 92 dropped
  AllocCounter::stop();
  EXPECT_EQ(AllocCounter::count(), 0u);
  EXPECT_EQ(t.dropped(), 92u);
}

namespace {
// A thread that pins itself to one CPU (and takes SCHED_FIFO when it may) and creates the
// live view's threads, as the cycle thread would.
struct PinnedCreator {
  core::ThreadScheduling creator, telemetry, server;
  bool fifo = false;
};
PinnedCreator create_from_a_pinned_thread() {
  PinnedCreator out;
  std::thread th([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(0, &one);
    pthread_setaffinity_np(pthread_self(), sizeof one, &one);
    sched_param p{};
    p.sched_priority = 10;
    out.fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    out.creator = core::current_thread_scheduling();
    core::TelemetrySetup s = setup_without_server();
    s.live.dashboard = true;
    s.live.port = 0;
    core::Telemetry t({"time_s"}, s);
    for (int i = 0; i < 200 && (t.telemetry_thread().cpus == 0 || t.server()->server_thread().cpus == 0); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    out.telemetry = t.telemetry_thread();
    out.server = t.server()->server_thread();
    // back to normal before the threads end (a SCHED_FIFO thread must not spin here)
    sched_param q{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &q);
  });
  th.join();
  return out;
}
}  // namespace

TEST(Telemetry, ItsThreadsRunAtNormalPriorityOnEveryCpuWhateverTheirCreator) {
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  const PinnedCreator r = create_from_a_pinned_thread();
  EXPECT_EQ(r.creator.cpus, 1);
  if (r.fifo) {
    EXPECT_EQ(r.creator.policy, SCHED_FIFO);
  }
  for (const auto& s : {r.telemetry, r.server}) {
    EXPECT_EQ(s.policy, SCHED_OTHER);
    EXPECT_EQ(s.priority, 0);
    EXPECT_EQ(s.cpus, cpus) << "the helper threads kept the creator's affinity";
  }
  std::printf("creator: %d CPU(s), %s; telemetry and server threads: %d CPUs, SCHED_OTHER\n", r.creator.cpus,
              r.fifo ? "SCHED_FIFO 10" : "SCHED_FIFO not permitted here", r.telemetry.cpus);
}
