#pragma once
// The cycle's log: plugins post fixed-size events (sdk::Event) from the cycle; a slow thread
// drains them into an spdlog logger.
//
// A bounded lock-free multi-producer queue (after D. Vyukov's bounded MPMC queue: one sequence
// number per cell), so plugin threads other than the cycle may post too. post() never blocks and
// never allocates; when the queue is full the event is dropped and counted. One thread drains.
// The capacity is rounded up to a power of two.
#include <mint/sdk/events.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace spdlog {
class logger;
}

namespace mint::core {

class EventQueue final : public sdk::EventSink {
 public:
  explicit EventQueue(std::size_t capacity = 4096);  // throws std::invalid_argument if 0

  void post(const sdk::Event& e) noexcept override;

  // Consumer: takes one event; false when empty.
  bool try_pop(sdk::Event& out) noexcept;

  // Consumer: logs every queued event as "[<t> s] <source>: <message>" at its level, the
  // message's first "{}" replaced by a and the second by b (fmt). A message fmt cannot format
  // is logged as written, followed by "(a=.., b=..)". Drops since the last drain are reported
  // as one warning. Returns the number of events drained.
  // `seen`, when given, is called with each event after it is logged (the status file's last
  // fault and link state).
  std::size_t drain(spdlog::logger& log, const std::function<void(const sdk::Event&)>& seen = {});

  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::size_t capacity() const noexcept { return mask_ + 1; }

  // The text drain() logs for one event (without level and time).
  static std::string format_message(const sdk::Event& e);
  // "debug", "info", "warn", "error": an event's level as the live view and events.jsonl name it.
  static const char* level_name(sdk::EventLevel l) noexcept;

 private:
  struct Cell {
    std::atomic<std::size_t> sequence;
    sdk::Event event;
  };
  static constexpr std::size_t kCacheLine = 64;

  std::size_t mask_;
  std::unique_ptr<Cell[]> cells_;
  alignas(kCacheLine) std::atomic<std::size_t> enqueue_pos_{0};
  alignas(kCacheLine) std::atomic<std::size_t> dequeue_pos_{0};
  alignas(kCacheLine) std::atomic<std::uint64_t> dropped_{0};
  std::uint64_t dropped_reported_ = 0;  // consumer only
};

}  // namespace mint::core
