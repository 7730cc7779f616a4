// The lock-free hand-off from an I/O thread to the cycle (sdk/src/transport/latest_sample.hpp).
#include <transport/latest_sample.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using namespace mint::sdk::transport;

TEST(LatestSample, EmptyUntilTheFirstPublish) {
  LatestSample l;
  Sample s;
  ASSERT_TRUE(l.read(s));
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(freshness(s, 1'000'000, 10), Freshness::none);
  l.publish(4.5, 1000);
  ASSERT_TRUE(l.read(s));
  EXPECT_EQ(s.value, 4.5);
  EXPECT_EQ(s.stamp_ns, 1000);
  EXPECT_EQ(s.count, 1u);
}

TEST(LatestSample, FreshUpToMaxAgeThenStale) {
  Sample s{1.0, 5'000'000, 3};
  const mint::sdk::TimeNs max_age = 30'000'000;  // 30 ms
  EXPECT_EQ(freshness(s, 5'000'000, max_age), Freshness::fresh);
  EXPECT_EQ(freshness(s, 35'000'000, max_age), Freshness::fresh) << "exactly max_age old: still fresh";
  EXPECT_EQ(freshness(s, 35'000'001, max_age), Freshness::stale);
}

// A writer publishes (v, stamp = v) pairs as fast as it can; every copy the reader takes must
// be one pair, never a mix of two publishes.
TEST(LatestSample, ReadsAreNeverTornWhileTheWriterRuns) {
  LatestSample l;
  std::atomic<bool> done{false};
  constexpr int kWrites = 200'000;
  std::thread writer([&] {
    for (int i = 1; i <= kWrites; ++i) l.publish(static_cast<double>(i), i);
    done = true;
  });
  std::uint64_t reads = 0, torn = 0, backwards = 0;
  std::uint64_t last_count = 0;
  while (!done || reads == 0) {
    Sample s;
    if (!l.read(s)) continue;
    ++reads;
    if (s.count == 0) continue;
    if (static_cast<mint::sdk::TimeNs>(s.value) != s.stamp_ns || s.count != static_cast<std::uint64_t>(s.stamp_ns))
      ++torn;
    if (s.count < last_count) ++backwards;
    last_count = s.count;
  }
  writer.join();
  Sample end;
  ASSERT_TRUE(l.read(end));
  EXPECT_EQ(end.count, static_cast<std::uint64_t>(kWrites));
  EXPECT_EQ(torn, 0u) << "of " << reads << " reads";
  EXPECT_EQ(backwards, 0u);
  EXPECT_GT(reads, 0u);
}
