#pragma once
// The one in-flight history: the last N values of something pushed once per cycle, such as the
// increments sent and not yet executed (a module predicting where the robot is heading, a
// simulated robot's transport delay, a simulated controller's setpoint) or the poses of the last
// cycles. Fixed capacity, in place: nothing allocates after construction, push() overwrites the
// oldest value when full, and nothing throws unless copying a T does.
//
// Every value is stored twice (at i and i + N), so the newest k values are always one
// contiguous span, oldest first, that a caller can walk or compose without copying.
#include <array>
#include <cstddef>
#include <span>

namespace mint::sdk {

// Capacity for a robot's transport delay in cycles (sim_kuka accepts up to 100).
inline constexpr std::size_t kMaxInFlightCycles = 128;

template <class T, std::size_t N>
class History {
  static_assert(N > 0, "a history holds at least one value");

 public:
  History() = default;
  // Every slot starts as `fill` (what a slot holds before its first push; never read through
  // ago() or last(), which only see pushed values).
  explicit History(const T& fill) { data_.fill(fill); }

  // Appends the newest value (overwrites the oldest when full).
  void push(const T& value) {
    data_[head_] = value;
    data_[head_ + N] = value;
    head_ = head_ + 1 == N ? 0 : head_ + 1;
    if (size_ < N) ++size_;
  }
  // Replaces the newest value (size() > 0).
  void replace_newest(const T& value) {
    const std::size_t i = index(0);
    data_[i] = value;
    data_[i + N] = value;
  }
  void clear() noexcept {
    head_ = 0;
    size_ = 0;
  }

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  static constexpr std::size_t capacity() noexcept { return N; }

  // The value pushed `n` pushes before the newest (0: the newest); n < size().
  const T& ago(std::size_t n) const noexcept { return data_[index(n)]; }
  const T& newest() const noexcept { return ago(0); }

  // The newest k values (k <= size()), oldest first.
  std::span<const T> last(std::size_t k) const noexcept { return {data_.data() + (head_ + N - k) % N, k}; }

 private:
  std::size_t index(std::size_t n) const noexcept { return (head_ + 2 * N - 1 - n) % N; }

  std::array<T, 2 * N> data_{};
  std::size_t head_ = 0;  // where the next push goes
  std::size_t size_ = 0;
};

}  // namespace mint::sdk
