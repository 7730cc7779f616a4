#pragma once
// A serial device played by a test: the master side of a pseudo-terminal pair, whose slave side
// the serial source opens like a serial port (no hardware, nothing but the local machine).
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

namespace mint::testing {

// The device side: writes `bytes` every 2 ms until stopped (a continuously sending sensor), so
// the test does not depend on when the source opened the port.
class FakeDevice {
 public:
  FakeDevice() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0)
      throw std::runtime_error("no pseudo-terminal");
    slave_name_ = ::ptsname(master_);
  }
  ~FakeDevice() {
    stop_sending();
    if (master_ >= 0) ::close(master_);
  }
  const std::string& port() const { return slave_name_; }

  void send_continuously(const std::string& bytes) {
    stop_sending();
    running_ = true;
    thread_ = std::thread([this, bytes] {
      for (int i = 0; running_ && i < 20'000; ++i) {  // bounded: at most ~40 s
        if (::write(master_, bytes.data(), bytes.size()) < 0) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  void stop_sending() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  void hang_up() {
    stop_sending();
    ::close(master_);
    master_ = -1;
  }

 private:
  int master_ = -1;
  std::string slave_name_;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace mint::testing
