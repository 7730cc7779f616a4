// mint-modbus-plane-server: the test server as a program, for runs by hand. Serves the
// prototype's three wire signals for fixed distances (S1, S3: 4-20 mA over 20..500 mm, S2:
// 0-10 V over 50..400 mm; 16 bit over 0-24 mA / 0-10 V) in input registers 0, 1, 2 of
// 127.0.0.1:PORT, and ends by itself after SECONDS.
//   mint-modbus-plane-server PORT SECONDS D1_MM D2_MM D3_MM
#include "modbus_test_server.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s PORT SECONDS D1_MM D2_MM D3_MM\n", argv[0]);
    return 2;
  }
  const int port = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]);
  const double d[3] = {std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5])};
  auto mA = [](double mm) { return 4.0 + 16.0 * (mm - 20.0) / 480.0; };
  auto V = [](double mm) { return 10.0 * (mm - 50.0) / 350.0; };
  const double sig[3] = {mA(d[0]), V(d[1]), mA(d[2])};
  const double full[3] = {24.0, 10.0, 24.0};
  std::uint16_t regs[3];
  for (int i = 0; i < 3; ++i) regs[i] = static_cast<std::uint16_t>(std::lround(sig[i] / full[i] * 32767.0));
  mint::testing::ModbusTestServer server(8, seconds, port);
  server.set_inputs(0, regs, 3);
  std::printf("serving 127.0.0.1:%d for %g s: %.3f mA, %.3f V, %.3f mA\n", server.port(), seconds, sig[0], sig[1],
              sig[2]);
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  std::printf("requests %llu, replies %llu\n", static_cast<unsigned long long>(server.requests()),
              static_cast<unsigned long long>(server.replies()));
  return 0;
}
