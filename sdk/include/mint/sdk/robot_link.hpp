#pragma once
// The link to a robot controller that paces the cycle, as every robot plugin sees it:
//
//   waiting ──first packet──▶ connected ──no packet for silent_after──▶ silent
//                                 ▲                                       │
//                                 └──── a packet again (same session, ────┘
//                                       or a new one: the controller restarted)
//
// and, with the policy `end_after_silence`, silent ──that long──▶ ended (the run ends with the
// reason "controller silent for N s (last IPOC …, peer)"). What a session is belongs to the
// protocol (RSI: a new IPOC base or a new sender port from the controller's host): the plugin
// says it with on_packet(..., new_session). Each transition is posted once as an event with the
// link's time, the last counter (IPOC) and the peer; sessions and silences are counted for
// summary.json (report()). Everything is fixed size: no allocation, no lock, no throw, so the
// cycle may drive it.
#include <mint/sdk/events.hpp>
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

#include <cstdint>
#include <cstdio>
#include <string_view>

namespace mint::sdk {

enum class LinkState : std::uint8_t { waiting, connected, silent, ended };

constexpr const char* to_string(LinkState s) noexcept {
  switch (s) {
    case LinkState::waiting: return "waiting";
    case LinkState::connected: return "connected";
    case LinkState::silent: return "silent";
    case LinkState::ended: return "ended";
  }
  return "unknown";
}

struct LinkPolicy {
  TimeNs silent_after_ns = 100'000'000;  // no packet this long after the last one: silent
  TimeNs end_after_silence_ns = 0;       // 0: a silence keeps waiting (a server at the cell)
};

class RobotLink {
 public:
  RobotLink(EventSink& events, const char* source, LinkPolicy policy) noexcept
      : events_(events), source_(source), policy_(policy) {}

  LinkState state() const noexcept { return state_; }
  bool live() const noexcept { return state_ == LinkState::connected; }
  std::uint64_t sessions() const noexcept { return sessions_; }
  std::uint64_t silences() const noexcept { return silences_; }
  std::uint64_t last_counter() const noexcept { return last_counter_; }
  TimeNs last_packet_ns() const noexcept { return last_packet_ns_; }
  const LinkPolicy& policy() const noexcept { return policy_; }
  const char* peer() const noexcept { return peer_; }

  // A valid packet at `now_ns` (the plugin's monotonic time) with the protocol's counter (IPOC),
  // from `peer` (printable). new_session: the protocol sees a new session (always true for the
  // first packet). Returns true when this packet began a session or ended a silence.
  bool on_packet(TimeNs now_ns, std::uint64_t counter, std::string_view peer, bool new_session) noexcept {
    const LinkState before = state_;
    if (before == LinkState::ended) return false;
    const bool first = sessions_ == 0;
    if (first || new_session) {
      ++sessions_;
      set_peer(peer);
      post(EventLevel::info,
           first ? "link connected: session 1 from {text}, first IPOC {}"
                 : "link connected: session {1} from {text}, IPOC {0} (the controller restarted: a new session)",
           static_cast<double>(counter), static_cast<double>(sessions_), now_ns);
    } else if (before == LinkState::silent) {
      post(EventLevel::info, "link connected again: session {1} from {text} resumes at IPOC {0}",
           static_cast<double>(counter), static_cast<double>(sessions_), now_ns);
    }
    state_ = LinkState::connected;
    last_counter_ = counter;
    last_packet_ns_ = now_ns;
    return before != LinkState::connected || new_session;
  }

  // When the link should next be looked at without a packet (the silence or the end deadline),
  // or -1 when no deadline is pending. A receive waits no longer than this.
  TimeNs next_deadline_ns() const noexcept {
    if (state_ == LinkState::connected) return last_packet_ns_ + policy_.silent_after_ns;
    if (state_ == LinkState::silent && policy_.end_after_silence_ns > 0)
      return last_packet_ns_ + policy_.end_after_silence_ns;
    return -1;
  }

  // No packet up to `now_ns`: the link may go silent, or (end policy) end. Returns the state.
  LinkState on_quiet(TimeNs now_ns) noexcept {
    if (state_ == LinkState::connected && now_ns - last_packet_ns_ >= policy_.silent_after_ns) {
      state_ = LinkState::silent;
      ++silences_;
      post(EventLevel::warn,
           policy_.end_after_silence_ns > 0
               ? "link silent: no packet from {text} for {1} ms after IPOC {0}; nothing is commanded, the run ends if "
                 "it stays silent"
               : "link silent: no packet from {text} for {1} ms after IPOC {0}; nothing is commanded, waiting for the "
                 "controller",
           static_cast<double>(last_counter_), static_cast<double>(policy_.silent_after_ns) / 1e6, now_ns);
    }
    if (state_ == LinkState::silent && policy_.end_after_silence_ns > 0 &&
        now_ns - last_packet_ns_ >= policy_.end_after_silence_ns) {
      state_ = LinkState::ended;
      std::snprintf(reason_, sizeof reason_, "controller silent for %g s (last IPOC %llu, %s)",
                    static_cast<double>(policy_.end_after_silence_ns) / 1e9,
                    static_cast<unsigned long long>(last_counter_), peer_);
      post(EventLevel::error, "link ended: {text}", static_cast<double>(last_counter_), kNaN, now_ns, reason_);
    }
    return state_;
  }

  // The run's stop reason once ended, else nullptr.
  const char* end_reason() const noexcept { return state_ == LinkState::ended ? reason_ : nullptr; }

  void report(ReportSink& sink) const {
    sink.text("link_state", to_string(state_));
    sink.number("link_sessions", static_cast<double>(sessions_));
    sink.number("link_silences", static_cast<double>(silences_));
  }

 private:
  void set_peer(std::string_view p) noexcept {
    const std::size_t n = p.size() < sizeof peer_ - 1 ? p.size() : sizeof peer_ - 1;
    for (std::size_t i = 0; i < n; ++i) peer_[i] = p[i];
    peer_[n] = 0;
  }
  void post(EventLevel level, const char* message, double a, double b, TimeNs now_ns,
            const char* text = nullptr) noexcept {
    Event e;
    e.stamp_ns = now_ns;
    e.level = level;
    e.source = source_;
    e.message = message;
    e.a = a;
    e.b = b;
    e.set_text(text ? text : peer_);
    events_.post(e);
  }

  EventSink& events_;
  const char* source_;
  LinkPolicy policy_;
  LinkState state_ = LinkState::waiting;
  std::uint64_t sessions_ = 0, silences_ = 0, last_counter_ = 0;
  TimeNs last_packet_ns_ = 0;
  char peer_[64] = "none";
  char reason_[192] = {};  // the log line carries its first kEventTextChars - 1
};

}  // namespace mint::sdk
