#pragma once
// Logging from the cycle: a fixed-size event is posted into a preallocated lock-free queue; the
// host's writer thread turns it into a log line. `message` must be a string literal (or
// otherwise outlive the run): only the pointer is copied. Dropped events are counted.
// A short text of the moment (a peer's address, a reason's name) travels by value in `text`
// and replaces "{text}" in the message.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include <mint/sdk/types.hpp>

namespace mint::sdk {

enum class EventLevel : std::uint8_t { debug, info, warn, error };

inline constexpr std::size_t kEventTextChars = 96;

struct Event {
  TimeNs stamp_ns = 0;
  EventLevel level = EventLevel::info;
  const char* source = "";   // instance name (stable pointer owned by the host)
  const char* message = "";  // a literal, may contain {} for a and b, and {text}
  double a = kNaN;
  double b = kNaN;
  char text[kEventTextChars] = {};  // NUL-terminated, replaces {text}

  // Copies `t` into text, cut to kEventTextChars - 1 characters. No allocation.
  void set_text(std::string_view t) noexcept {
    const std::size_t n = t.size() < kEventTextChars - 1 ? t.size() : kEventTextChars - 1;
    std::memcpy(text, t.data(), n);
    text[n] = 0;
  }
};

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void post(const Event& e) noexcept = 0;  // never blocks, never allocates
};

}  // namespace mint::sdk
