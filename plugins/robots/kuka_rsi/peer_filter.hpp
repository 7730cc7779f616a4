#pragma once
// Which sender is the controller. The configuration names the controller's host (an IP address:
// only that host may drive the robot), its host and port ("IP:PORT": only that socket may), or
// says that any host may (`any`; `auto` is the same and is accepted only on a loopback listen
// address). A session latches the sender's address and port. Every other sender is classified:
//   - foreign: not the configured host (or not its pinned port), or another host while the
//     session is live: dropped;
//   - contested: the session's host from another port while the session is live: two senders of
//     the controller's address at once, a fault (the caller answers zero and Stop, and ends);
//   - refused: an allowed sender that would begin a new session before the session's sender has
//     been quiet for new_session_after (a restarted RSI program sends from a new port, but so
//     does an impostor that waits for a gap): dropped.
// After that silence a packet from an allowed sender begins a new session.
#include <mint/rsi/udp_endpoint.hpp>

#include <arpa/inet.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>

namespace mint::kuka_rsi {

enum class Sender : std::uint8_t { peer, new_peer, foreign, contested, refused };

class PeerFilter {
 public:
  struct Rule {
    std::optional<rsi::UdpEndpoint> controller;  // nullopt: any host
    bool port_pinned = false;                    // controller: "IP:PORT"
    std::int64_t new_session_after_ns = 0;       // quiet time before another sender may begin a session
  };

  PeerFilter() = default;  // any host, any time
  explicit PeerFilter(const Rule& rule) : rule_(rule) {}

  // What a datagram from `from` is, given whether the session is live and how long its sender
  // has been quiet. No allocation.
  Sender classify(const rsi::UdpEndpoint& from, bool session_live, std::int64_t quiet_ns) const noexcept {
    if (rule_.controller) {
      const bool allowed =
          rule_.port_pinned ? rule_.controller->same_endpoint(from) : rule_.controller->same_address(from);
      if (!allowed) return Sender::foreign;
    }
    if (!known()) return Sender::new_peer;
    if (peer_.same_endpoint(from)) return Sender::peer;
    if (rule_.port_pinned) return Sender::new_peer;  // cannot happen: one endpoint is allowed
    if (session_live) return peer_.same_address(from) ? Sender::contested : Sender::foreign;
    return quiet_ns >= rule_.new_session_after_ns ? Sender::new_peer : Sender::refused;
  }

  // Is this the sender of the current session?
  bool is_peer(const rsi::UdpEndpoint& from) const noexcept { return known() && peer_.same_endpoint(from); }
  // The cycle thread, for the first packet of a session. stop() on the watchdog thread reads the
  // peer only while the cycle is stuck (not latching), or after the loop.
  void latch(const rsi::UdpEndpoint& from) noexcept {
    peer_ = from;
    format(from, text_, sizeof text_);
    known_.store(true, std::memory_order_release);
  }
  bool known() const noexcept { return known_.load(std::memory_order_acquire); }
  const rsi::UdpEndpoint& peer() const noexcept { return peer_; }
  const char* peer_text() const noexcept { return text_; }

  // "a.b.c.d:port" or "[v6]:port" without allocating.
  static void format(const rsi::UdpEndpoint& e, char* out, std::size_t size) noexcept {
    char host[INET6_ADDRSTRLEN] = "?";
    if (e.family() == AF_INET) {
      const auto* a = reinterpret_cast<const sockaddr_in*>(&e.storage);
      ::inet_ntop(AF_INET, &a->sin_addr, host, sizeof host);
      std::snprintf(out, size, "%s:%u", host, static_cast<unsigned>(e.port()));
    } else {
      const auto* a = reinterpret_cast<const sockaddr_in6*>(&e.storage);
      ::inet_ntop(AF_INET6, &a->sin6_addr, host, sizeof host);
      std::snprintf(out, size, "[%s]:%u", host, static_cast<unsigned>(e.port()));
    }
  }

 private:
  Rule rule_;
  rsi::UdpEndpoint peer_;
  char text_[64] = "none";
  std::atomic<bool> known_{false};
};

}  // namespace mint::kuka_rsi
