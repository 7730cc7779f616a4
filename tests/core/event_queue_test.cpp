// EventQueue: formatting, levels, drops, and several producers at once.
#include <mint/core/event_queue.hpp>

#include <spdlog/logger.h>
#include <spdlog/sinks/ostream_sink.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

using mint::core::EventQueue;
using mint::sdk::Event;
using mint::sdk::EventLevel;

namespace {
struct CapturingLog {
  std::ostringstream out;
  std::shared_ptr<spdlog::logger> logger;
  CapturingLog() {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_st>(out);
    logger = std::make_shared<spdlog::logger>("events", sink);
    logger->set_pattern("%l|%v");
    logger->set_level(spdlog::level::trace);
  }
};
}  // namespace

TEST(EventQueue, DrainFormatsEachEventAtItsLevel) {
  EventQueue q(16);
  q.post(Event{1'500'000'000, EventLevel::warn, "perp.S1", "distance {} mm outside {} mm", 12.5, 3.0});
  q.post(Event{2'000'000, EventLevel::info, "robot", "connected", mint::sdk::kNaN, mint::sdk::kNaN});
  q.post(Event{0, EventLevel::error, "perp", "gap of {} cycles", 4.0, mint::sdk::kNaN});
  q.post(Event{10, EventLevel::debug, "", "no source", 0.0, 0.0});
  CapturingLog log;
  EXPECT_EQ(q.drain(*log.logger), 4u);
  EXPECT_EQ(log.out.str(),
            "warning|[1.500 s] perp.S1: distance 12.5 mm outside 3 mm\n"
            "info|[0.002 s] robot: connected\n"
            "error|[0.000 s] perp: gap of 4 cycles\n"
            "debug|[0.000 s] no source\n");
  EXPECT_EQ(q.drain(*log.logger), 0u);
  EXPECT_EQ(q.dropped(), 0u);
}

TEST(EventQueue, AMessageFmtCannotFormatIsLoggedAsWritten) {
  EXPECT_EQ(EventQueue::format_message(Event{0, EventLevel::info, "m", "bad {:d} spec", 1.5, mint::sdk::kNaN}),
            "m: bad {:d} spec (a=1.5, b=nan)");
  EXPECT_EQ(EventQueue::format_message(Event{0, EventLevel::info, "m", "three {} {} {}", 1.0, 2.0}),
            "m: three {} {} {} (a=1, b=2)");
  EXPECT_EQ(EventQueue::format_message(Event{0, EventLevel::info, nullptr, nullptr, 1.0, 2.0}), "");
}

// {text}: a short text of the moment travels by value in the event (a peer, a reason's name),
// cut to fit, braces in it printed as they are.
TEST(EventQueue, TheEventsOwnTextReplacesTextInTheMessage) {
  Event e{0, EventLevel::info, "robot", "session {1} from {text}, IPOC {0}", 1200.0, 2.0};
  e.set_text("127.0.0.1:40000");
  EXPECT_EQ(EventQueue::format_message(e), "robot: session 2 from 127.0.0.1:40000, IPOC 1200");
  e.message = "reason {text}";
  e.set_text("a{b}");
  EXPECT_EQ(EventQueue::format_message(e), "robot: reason a{b}");
  e.set_text(std::string(500, 'x'));
  EXPECT_EQ(EventQueue::format_message(e), "robot: reason " + std::string(mint::sdk::kEventTextChars - 1, 'x'));
  e.message = "no text here {}";
  EXPECT_EQ(EventQueue::format_message(e), "robot: no text here 1200");
}

TEST(EventQueue, AFullQueueDropsCountsAndReportsOnce) {
  EventQueue q(5);
  EXPECT_EQ(q.capacity(), 8u);  // rounded up to a power of two
  for (int i = 0; i < 11; ++i) q.post(Event{i, EventLevel::info, "s", "event {}", double(i), 0.0});
  EXPECT_EQ(q.dropped(), 3u);
  CapturingLog log;
  EXPECT_EQ(q.drain(*log.logger), 8u);
  const std::string text = log.out.str();
  EXPECT_NE(text.find("info|[0.000 s] s: event 0\n"), std::string::npos);
  EXPECT_NE(text.find("info|[0.000 s] s: event 7\n"), std::string::npos);
  EXPECT_EQ(text.find("event 8"), std::string::npos);
  EXPECT_NE(text.find("warning|3 cycle events dropped (event queue of 8 full)\n"), std::string::npos);
  // Reported once: the next drain says nothing more.
  CapturingLog again;
  EXPECT_EQ(q.drain(*again.logger), 0u);
  EXPECT_EQ(again.out.str(), "");
  // And the queue works again after being full.
  q.post(Event{0, EventLevel::info, "s", "after", 0.0, 0.0});
  Event e;
  ASSERT_TRUE(q.try_pop(e));
  EXPECT_STREQ(e.message, "after");
}

TEST(EventQueue, SeveralProducersLoseNothingAndKeepEachOnesOrder) {
  constexpr int kThreads = 4;
  constexpr int kEach = 20000;
  EventQueue q(1 << 17);  // room for all: no drop allowed
  std::vector<std::thread> producers;
  for (int t = 0; t < kThreads; ++t)
    producers.emplace_back([&q, t] {
      for (int i = 0; i < kEach; ++i) q.post(Event{i, EventLevel::info, "p", "{} {}", double(t), double(i)});
    });
  // Consume while they produce.
  std::vector<int> next(kThreads, 0);
  int received = 0, wrong = 0;
  Event e;
  auto take = [&] {
    while (q.try_pop(e)) {
      const int t = static_cast<int>(e.a);
      if (t < 0 || t >= kThreads || static_cast<int>(e.b) != next[t]) ++wrong;
      else ++next[t];
      ++received;
    }
  };
  for (int spins = 0; spins < 1000000 && received < kThreads * kEach; ++spins) take();
  for (auto& p : producers) p.join();
  take();
  EXPECT_EQ(received, kThreads * kEach);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(q.dropped(), 0u);
}

TEST(EventQueue, RefusesZeroCapacity) { EXPECT_THROW(EventQueue(0), std::invalid_argument); }
