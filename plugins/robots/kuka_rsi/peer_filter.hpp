#pragma once
// Which sender is the controller. The configuration names the controller's host (an IP address:
// only that host may drive the robot), or says that any host may (`any`; `auto` is the same and
// is accepted only on a loopback listen address). A session latches the sender's address and
// port: while it is live every other sender is dropped (and counted by the caller); after a
// silence, a packet from an allowed host may begin a new session (a restarted RSI program sends
// from a new port).
#include <mint/rsi/udp_endpoint.hpp>

#include <arpa/inet.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <optional>

namespace mint::kuka_rsi {

class PeerFilter {
 public:
  PeerFilter() = default;  // any host
  explicit PeerFilter(const std::optional<rsi::UdpEndpoint>& controller_host)
      : fixed_ip_(controller_host.value_or(rsi::UdpEndpoint{})), has_fixed_ip_(controller_host.has_value()) {}

  // May this host be the controller at all?
  bool host_allowed(const rsi::UdpEndpoint& from) const noexcept {
    return !has_fixed_ip_ || fixed_ip_.same_address(from);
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
  rsi::UdpEndpoint fixed_ip_;
  bool has_fixed_ip_ = false;
  rsi::UdpEndpoint peer_;
  char text_[64] = "none";
  std::atomic<bool> known_{false};
};

}  // namespace mint::kuka_rsi
