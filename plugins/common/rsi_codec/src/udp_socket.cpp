#include <mint/rsi/udp_socket.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace mint::rsi {
namespace {

std::int64_t now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

UdpSocket::UdpSocket(const UdpEndpoint& local) {
  fd_ = ::socket(local.family(), SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0)
    throw std::runtime_error("cannot open a UDP socket for " + local.to_string() + ": " + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local.storage), local.length) != 0) {
    const int e = errno;
    close();
    throw std::runtime_error("cannot bind UDP " + local.to_string() + ": " + std::strerror(e));
  }
}

UdpSocket::~UdpSocket() { close(); }

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void UdpSocket::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

UdpEndpoint UdpSocket::local_endpoint() const {
  UdpEndpoint e;
  e.length = sizeof e.storage;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&e.storage), &e.length) != 0) return {};
  return e;
}

UdpSocket::Status UdpSocket::receive(std::span<char> buffer, std::int64_t timeout_ns, Datagram& out) noexcept {
  const std::int64_t deadline = now_ns() + (timeout_ns > 0 ? timeout_ns : 0);
  while (true) {
    out.from.length = sizeof out.from.storage;
    // MSG_TRUNC: the return value is the datagram's real length even when it was cut.
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&out.from.storage), &out.from.length);
    if (n >= 0) {
      out.full_size = static_cast<std::size_t>(n);
      out.size = out.full_size < buffer.size() ? out.full_size : buffer.size();
      return Status::datagram;
    }
    if (errno == EINTR) continue;
    // An ICMP "port unreachable" from an earlier send: not about this datagram.
    if (errno == ECONNREFUSED) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      last_errno_ = errno;
      return Status::error;
    }
    const std::int64_t left = deadline - now_ns();
    if (left <= 0) return Status::timeout;
    pollfd pfd{fd_, POLLIN, 0};
    const timespec ts{static_cast<time_t>(left / 1'000'000'000), static_cast<long>(left % 1'000'000'000)};
    const int r = ::ppoll(&pfd, 1, &ts, nullptr);
    if (r < 0 && errno != EINTR) {
      last_errno_ = errno;
      return Status::error;
    }
  }
}

bool UdpSocket::send_to(std::span<const char> bytes, const UdpEndpoint& to) noexcept {
  while (true) {
    const ssize_t n =
        ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to.storage), to.length);
    if (n >= 0) return true;
    if (errno == EINTR) continue;
    last_errno_ = errno;
    return false;
  }
}

}  // namespace mint::rsi
