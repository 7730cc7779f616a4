#include <mint/core/event_queue.hpp>

#include <fmt/format.h>
#include <spdlog/logger.h>

#include <bit>
#include <stdexcept>

namespace mint::core {

namespace {
spdlog::level::level_enum to_spdlog(sdk::EventLevel l) {
  switch (l) {
    case sdk::EventLevel::debug: return spdlog::level::debug;
    case sdk::EventLevel::info: return spdlog::level::info;
    case sdk::EventLevel::warn: return spdlog::level::warn;
    case sdk::EventLevel::error: return spdlog::level::err;
  }
  return spdlog::level::info;
}
}  // namespace

EventQueue::EventQueue(std::size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("EventQueue capacity must be at least 1");
  const std::size_t size = std::bit_ceil(capacity);
  mask_ = size - 1;
  cells_ = std::make_unique<Cell[]>(size);
  for (std::size_t i = 0; i < size; ++i) cells_[i].sequence.store(i, std::memory_order_relaxed);
}

void EventQueue::post(const sdk::Event& e) noexcept {
  std::size_t pos = enqueue_pos_.load(std::memory_order_relaxed);
  for (;;) {
    Cell& cell = cells_[pos & mask_];
    const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
    const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos);
    if (diff == 0) {
      // The cell is free for `pos`: claim the position, then fill and publish the cell.
      if (enqueue_pos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
        cell.event = e;
        cell.sequence.store(pos + 1, std::memory_order_release);
        return;
      }
    } else if (diff < 0) {
      dropped_.fetch_add(1, std::memory_order_relaxed);  // full: the consumer is a lap behind
      return;
    } else {
      pos = enqueue_pos_.load(std::memory_order_relaxed);  // another producer took it
    }
  }
}

bool EventQueue::try_pop(sdk::Event& out) noexcept {
  const std::size_t pos = dequeue_pos_.load(std::memory_order_relaxed);
  Cell& cell = cells_[pos & mask_];
  const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
  if (static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos + 1) < 0) return false;
  out = cell.event;
  dequeue_pos_.store(pos + 1, std::memory_order_relaxed);           // single consumer
  cell.sequence.store(pos + mask_ + 1, std::memory_order_release);  // free for the next lap
  return true;
}

const char* EventQueue::level_name(sdk::EventLevel l) noexcept {
  switch (l) {
    case sdk::EventLevel::debug: return "debug";
    case sdk::EventLevel::info: return "info";
    case sdk::EventLevel::warn: return "warn";
    case sdk::EventLevel::error: return "error";
  }
  return "info";
}

std::string EventQueue::format_message(const sdk::Event& e) {
  const char* source = e.source ? e.source : "";
  std::string message = e.message ? e.message : "";
  // {text}: the event's own short text, braces doubled so fmt prints them as they are.
  if (const auto at = message.find("{text}"); at != std::string::npos) {
    std::string t;
    for (const char* c = e.text; c < e.text + sdk::kEventTextChars && *c; ++c) {
      t += *c;
      if (*c == '{' || *c == '}') t += *c;
    }
    message.replace(at, 6, t);
  }
  std::string text;
  try {
    text = fmt::format(fmt::runtime(message), e.a, e.b);
  } catch (const fmt::format_error&) {
    text = fmt::format("{} (a={}, b={})", message, e.a, e.b);
  }
  return *source ? fmt::format("{}: {}", source, text) : text;
}

std::size_t EventQueue::drain(spdlog::logger& log, const std::function<void(const sdk::Event&)>& seen) {
  std::size_t n = 0;
  sdk::Event e;
  while (try_pop(e)) {
    log.log(to_spdlog(e.level), "[{:.3f} s] {}", static_cast<double>(e.stamp_ns) * 1e-9, format_message(e));
    if (seen) seen(e);
    ++n;
  }
  const std::uint64_t dropped_now = dropped();
  if (dropped_now != dropped_reported_) {
    log.warn("{} cycle events dropped (event queue of {} full)", dropped_now - dropped_reported_, capacity());
    dropped_reported_ = dropped_now;
  }
  return n;
}

}  // namespace mint::core
