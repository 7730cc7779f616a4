// sdk/local_ports.hpp: a port taken on this machine, read from /proc/net without a socket of its
// own (mint check), against sockets this test binds on loopback.
#include <mint/sdk/local_ports.hpp>

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

namespace {

struct Bound {
  int fd = -1;
  sockaddr_in address{};
  Bound(int type, bool listen_too) {
    fd = ::socket(AF_INET, type | SOCK_CLOEXEC, 0);
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    socklen_t n = sizeof address;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &n);
    if (listen_too) {
      EXPECT_EQ(::listen(fd, 1), 0);
    }
  }
  ~Bound() { ::close(fd); }
  const sockaddr* at() const { return reinterpret_cast<const sockaddr*>(&address); }
};

sockaddr_in with_address(const sockaddr_in& a, const char* ip) {
  sockaddr_in b = a;
  ::inet_pton(AF_INET, ip, &b.sin_addr);
  return b;
}

}  // namespace

TEST(LocalPorts, AUdpPortBoundHereIsTakenAndFreeOnceClosed) {
  sockaddr_in copy{};
  {
    const Bound udp(SOCK_DGRAM, false);
    copy = udp.address;
    EXPECT_EQ(mint::sdk::local_port_taken(udp.at(), false), std::optional<bool>(true));
    EXPECT_EQ(mint::sdk::local_port_taken(udp.at(), true), std::optional<bool>(false)) << "no TCP socket there";
    // The wildcard overlaps every address; another address of 127/8 does not.
    const sockaddr_in any = with_address(udp.address, "0.0.0.0");
    EXPECT_EQ(mint::sdk::local_port_taken(reinterpret_cast<const sockaddr*>(&any), false), std::optional<bool>(true));
    const sockaddr_in other = with_address(udp.address, "127.0.0.2");
    EXPECT_EQ(mint::sdk::local_port_taken(reinterpret_cast<const sockaddr*>(&other), false),
              std::optional<bool>(false));
  }
  EXPECT_EQ(mint::sdk::local_port_taken(reinterpret_cast<const sockaddr*>(&copy), false), std::optional<bool>(false));
}

TEST(LocalPorts, ATcpPortCountsOnlyWhenListening) {
  const Bound bound(SOCK_STREAM, false);
  EXPECT_EQ(mint::sdk::local_port_taken(bound.at(), true), std::optional<bool>(false)) << "bound, not listening";
  const Bound listening(SOCK_STREAM, true);
  EXPECT_EQ(mint::sdk::local_port_taken(listening.at(), true), std::optional<bool>(true));
}

TEST(LocalPorts, LoopbackIsAnAddressOfThisMachineADocumentationAddressIsNot) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
  EXPECT_EQ(mint::sdk::local_address_exists(reinterpret_cast<const sockaddr*>(&a)), std::optional<bool>(true));
  ::inet_pton(AF_INET, "192.0.2.77", &a.sin_addr);  // TEST-NET-1: never assigned
  EXPECT_EQ(mint::sdk::local_address_exists(reinterpret_cast<const sockaddr*>(&a)), std::optional<bool>(false));
  ::inet_pton(AF_INET, "0.0.0.0", &a.sin_addr);
  EXPECT_EQ(mint::sdk::local_address_exists(reinterpret_cast<const sockaddr*>(&a)), std::optional<bool>(true));
}
