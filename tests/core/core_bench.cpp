// What the cycle pays for the core's infrastructure: SPSC ring push+pop, a latency sample,
// a scheduler wait on the fake clock (pure bookkeeping), reading the monotonic clock, posting
// an event, and (writer side) formatting one CSV row.
#include <mint/core/clock.hpp>
#include <mint/core/event_queue.hpp>
#include <mint/core/recorder.hpp>
#include <mint/core/scheduler.hpp>
#include <mint/core/spsc_ring.hpp>
#include <mint/core/stats.hpp>

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

void BM_SpscPushPop(benchmark::State& state) {
  const auto width = static_cast<std::size_t>(state.range(0));
  mint::core::SpscRing ring(1024, width);
  std::vector<double> row(width, 1.5), out(width);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ring.try_push(row.data()));
    benchmark::DoNotOptimize(ring.try_pop(out.data()));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SpscPushPop)->Arg(8)->Arg(64)->Arg(256);

void BM_LatencyStatsAdd(benchmark::State& state) {
  mint::core::LatencyStats stats(1 << 16);
  double v = 0.0;
  for (auto _ : state) {
    stats.add(v);
    v += 1e-6;  // runs past capacity: the reservoir path is measured too
  }
  benchmark::DoNotOptimize(stats.summary().count);
}
BENCHMARK(BM_LatencyStatsAdd);

void BM_SchedulerWaitFakeClock(benchmark::State& state) {
  mint::core::FakeClock clock;
  mint::core::PeriodicScheduler scheduler(clock, 12'000'000);
  scheduler.start();
  for (auto _ : state) benchmark::DoNotOptimize(scheduler.wait_next());
}
BENCHMARK(BM_SchedulerWaitFakeClock);

void BM_MonotonicClockNow(benchmark::State& state) {
  mint::core::MonotonicClock clock;
  for (auto _ : state) benchmark::DoNotOptimize(clock.now_ns());
}
BENCHMARK(BM_MonotonicClockNow);

void BM_EventQueuePostPop(benchmark::State& state) {
  mint::core::EventQueue queue(4096);
  const mint::sdk::Event e{0, mint::sdk::EventLevel::info, "bench", "value {}", 1.0, 2.0};
  mint::sdk::Event out;
  for (auto _ : state) {
    queue.post(e);
    benchmark::DoNotOptimize(queue.try_pop(out));
  }
}
BENCHMARK(BM_EventQueuePostPop);

void BM_RecorderFormatRow(benchmark::State& state) {
  const auto width = static_cast<std::size_t>(state.range(0));
  std::vector<double> row(width);
  for (std::size_t i = 0; i < width; ++i) row[i] = 0.1 * static_cast<double>(i) + 1.0 / 3.0;
  std::string line;
  line.reserve(32 * width);
  for (auto _ : state) {
    line.clear();
    mint::core::Recorder::append_row(line, row.data(), width);
    benchmark::DoNotOptimize(line.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(width));
}
BENCHMARK(BM_RecorderFormatRow)->Arg(32);

}  // namespace
