// Proofs that the cycle-side calls do not allocate, with the counting operator new of
// sdk/testkit/alloc_counter (mint::alloc_counter). First: the counter itself counts.
#include <mint/core/event_queue.hpp>
#include <mint/core/limits.hpp>
#include <mint/core/recorder.hpp>
#include <mint/core/scheduler.hpp>
#include <mint/core/spsc_ring.hpp>
#include <mint/core/stats.hpp>
#include <mint/sdk/history.hpp>
#include <mint/sdk/step_limit.hpp>

#include <mint/alloc_counter.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

using mint::testing::AllocCounter;

namespace {
// Keeps the optimizer from removing allocations whose results are unused.
void* volatile sink;
}  // namespace

TEST(AllocCounter, CountsEveryKindOfAllocationOfThisThreadOnly) {
  AllocCounter::start();
  void* a = ::operator new(24);
  sink = a;
  ::operator delete(a);
  void* b = ::operator new[](100, std::nothrow);
  sink = b;
  ::operator delete[](b, std::nothrow);
  void* c = ::operator new (64, std::align_val_t{256});
  sink = c;
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(c) % 256, 0u);
  ::operator delete (c, std::align_val_t{256});
  auto v = std::make_unique<std::vector<double>>(1000);
  sink = v->data();
  v.reset();
  std::string long_text(200, 'x');  // beyond the small-string buffer
  sink = long_text.data();
  AllocCounter::stop();
  // new, new[] nothrow, aligned new, the vector object, its data, the string's buffer
  EXPECT_EQ(AllocCounter::count(), 6u);
  EXPECT_EQ(AllocCounter::deallocations(), 5u);  // the string is freed after stop()
}

TEST(AllocCounter, CountsOnlyWhileStartedAndOnlyTheCallingThread) {
  AllocCounter::start();
  std::thread other([] {
    for (int i = 0; i < 10; ++i) {  // another thread: not counted here
      int* p = new int(i);
      sink = p;
      delete p;
    }
  });
  other.join();  // (creating the thread itself allocates in this thread)
  const auto with_thread = AllocCounter::count();
  AllocCounter::stop();
  void* after = ::operator new(8);  // after stop: not counted
  sink = after;
  ::operator delete(after);
  EXPECT_EQ(AllocCounter::count(), with_thread);
  EXPECT_LT(with_thread, 10u);
  EXPECT_FALSE(AllocCounter::active());
}

TEST(NoAllocation, SpscRingPushAndPop) {
  mint::core::SpscRing ring(64, 16);
  double row[16] = {};
  double out[16];
  AllocCounter::start();
  for (int i = 0; i < 10000; ++i) {
    row[0] = i;
    ring.try_push(row);
    ring.try_push(row);
    ring.try_pop(out);
    ring.try_pop(out);
  }
  AllocCounter::stop();
  EXPECT_EQ(AllocCounter::count(), 0u);
  EXPECT_EQ(out[0], 9999.0);
}

TEST(NoAllocation, LatencyStatsAddEvenBeyondCapacity) {
  mint::core::LatencyStats stats(1000);
  AllocCounter::start();
  for (int i = 0; i < 5000; ++i) stats.add(i * 1e-6);  // fills, then samples a reservoir
  AllocCounter::stop();
  EXPECT_EQ(AllocCounter::count(), 0u);
  EXPECT_EQ(stats.summary().count, 5000u);
}

TEST(NoAllocation, RecorderPushIncludingDrops) {
  const auto path = std::filesystem::temp_directory_path() / ("mint_noalloc_" + std::to_string(::getpid()) + ".csv");
  {
    mint::core::Recorder recorder(path, {"time_s", "a", "b", "c"}, 128);
    double row[4] = {0, 1, 2, 3};
    AllocCounter::start();
    for (int i = 0; i < 1000; ++i) {  // more than the queue holds: some are dropped
      row[0] = i * 0.012;
      recorder.push(row);
    }
    AllocCounter::stop();
    EXPECT_EQ(AllocCounter::count(), 0u);
    recorder.close();
    EXPECT_EQ(recorder.rows_written() + recorder.rows_dropped(), 1000u);
  }
  std::filesystem::remove(path);
}

TEST(NoAllocation, EventQueuePostIncludingDrops) {
  mint::core::EventQueue q(64);
  AllocCounter::start();
  for (int i = 0; i < 200; ++i) q.post(mint::sdk::Event{i, mint::sdk::EventLevel::info, "s", "m {}", 1.0, 2.0});
  AllocCounter::stop();
  EXPECT_EQ(AllocCounter::count(), 0u);
  EXPECT_EQ(q.dropped(), 200u - 64u);
}

TEST(NoAllocation, SchedulerWait) {
  mint::core::FakeClock clock;
  mint::core::PeriodicScheduler s(clock, 1000);
  s.start();
  AllocCounter::start();
  for (int i = 0; i < 1000; ++i) {
    s.wait_next();
    clock.advance(i % 7 == 0 ? 2500 : 10);
  }
  AllocCounter::stop();
  EXPECT_EQ(AllocCounter::count(), 0u);
  EXPECT_GT(s.missed_cycles(), 0u);
}

TEST(NoAllocation, CorrectionLimiterStepLimitAndHistory) {
  using mint::sdk::Pose;
  mint::core::LimitsConfig limits;
  limits.max_step_rotation_rad = 0.002;
  limits.max_step_translation_mm = 0.5;
  limits.max_step_change_rotation_rad = 0.001;
  limits.max_step_change_translation_mm = 0.2;
  limits.max_total_rotation_rad = 0.1;
  limits.max_total_translation_mm = 10.0;
  mint::core::CorrectionLimiter limiter(limits);
  mint::sdk::History<Pose, 16> history(Pose::Identity());
  Pose request = Pose::Identity();
  request.linear() = Eigen::AngleAxisd(0.005, mint::sdk::Vec3(1, 1, 0).normalized()).toRotationMatrix();
  request.translation() = mint::sdk::Vec3(0.3, -0.4, 0.2);
  Pose composed = Pose::Identity();
  AllocCounter::start();
  for (int i = 0; i < 1000; ++i) {
    Pose inc = request;
    limiter.apply(inc);
    limiter.commit(inc);
    Pose step = request;
    mint::sdk::limit_step(step, {0.001, 0.1});
    history.push(step);
    for (const Pose& p : history.last(history.size() / 2)) composed = composed * p;
  }
  AllocCounter::stop();
  EXPECT_EQ(AllocCounter::count(), 0u);
  EXPECT_TRUE(composed.matrix().allFinite());
}
