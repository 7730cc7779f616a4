// The run's events for the dashboard (telemetry.hpp, LogLines).
#include <mint/core/event_queue.hpp>
#include <mint/core/telemetry.hpp>

#include <algorithm>

namespace mint::core {

LogLines::LogLines(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void LogLines::add(const sdk::Event& e) {
  if (e.level == sdk::EventLevel::debug) return;
  std::string text = EventQueue::format_message(e);
  std::lock_guard lock(mutex_);
  lines_.push_back(
      {++latest_, static_cast<double>(e.stamp_ns) * 1e-9, EventQueue::level_name(e.level), std::move(text)});
  if (lines_.size() > capacity_) lines_.pop_front();
}

std::string LogLines::json_after(std::uint64_t after) const {
  nlohmann::json lines = nlohmann::json::array();
  std::uint64_t next = 0;
  {
    std::lock_guard lock(mutex_);
    next = latest_;
    for (const Line& l : lines_)
      if (l.seq > after) lines.push_back({{"seq", l.seq}, {"t", l.t}, {"level", l.level}, {"text", l.text}});
  }
  // A plugin's text may hold anything: invalid UTF-8 is replaced, never an exception in a handler.
  return nlohmann::json{{"next", next}, {"lines", std::move(lines)}}.dump(-1, ' ', false,
                                                                          nlohmann::json::error_handler_t::replace);
}

}  // namespace mint::core
