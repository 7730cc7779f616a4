#pragma once
// The cycle's watchdog: a thread of its own that notices when the cycle thread stops coming
// back from a stage (a plugin that deadlocks or spins) and makes the robot stop.
//
// The cycle thread arms it before each stage with that stage's allowance and disarms it when the
// stage is over; arm/disarm are two atomic stores (no lock, no allocation). The watchdog wakes
// every `poll` and trips when an armed deadline has passed and the cycle thread is really stuck:
// blocked (sleeping, waiting on a lock or I/O), or running and burning CPU in the stage. A cycle
// thread that is only waiting for a CPU (a loaded machine without real-time priority, or the
// whole process paused) is given more time: that is not a plugin's fault. start() must be
// called from the cycle thread.
//
// On a trip it calls on_trip(stage, late_ns) once, on its own thread. If the cycle thread is
// still inside the stage `grace` later, it calls on_no_return(stage) (the runtime ends the
// process there: nothing else can take the stuck thread back).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include <ctime>

namespace mint::core {

class Watchdog {
 public:
  using TripFn = std::function<void(const char* stage, std::int64_t late_ns)>;
  using NoReturnFn = std::function<void(const char* stage)>;

  Watchdog(std::int64_t poll_ns, std::int64_t grace_ns, TripFn on_trip, NoReturnFn on_no_return);
  ~Watchdog();  // stops the thread
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void start();
  void stop();

  // Cycle thread. `stage` must outlive the run (a literal or a name the host keeps).
  void arm(const char* stage, std::int64_t allowance_ns) noexcept;
  void disarm() noexcept;

  bool tripped() const noexcept { return tripped_.load(std::memory_order_acquire); }
  const char* tripped_stage() const noexcept { return tripped_stage_.load(std::memory_order_acquire); }

  static std::int64_t now_ns() noexcept;  // steady clock

 private:
  void loop();

  const std::int64_t poll_ns_, grace_ns_;
  TripFn on_trip_;
  NoReturnFn on_no_return_;
  std::atomic<const char*> stage_{nullptr};
  std::atomic<std::int64_t> deadline_ns_{0};  // 0 = disarmed
  std::atomic<std::uint64_t> arm_count_{0};   // tells a new stage from the one that tripped
  std::atomic<bool> tripped_{false};
  std::atomic<const char*> tripped_stage_{nullptr};
  int cycle_tid_ = 0;            // the cycle thread (its /proc state)
  clockid_t cycle_cpu_clock_{};  // its CPU-time clock
  std::mutex mutex_;             // only for the watchdog's sleep: the cycle thread never takes it
  std::condition_variable wake_;
  bool running_ = false;
  std::thread thread_;
};

}  // namespace mint::core
