#pragma once
// A bounded lock-free queue of fixed-width rows of doubles, for exactly one producer thread and
// one consumer thread (the cycle hands its channel rows to the recorder's writer with it).
//
// Wait-free on both sides: each call is a bounded number of loads, stores and one memcpy; it
// never blocks and never allocates (storage is allocated once, in the constructor). The
// producer owns `head_`, the consumer owns `tail_`; each publishes its index with a release
// store and reads the other's with an acquire load, so a row is fully written before the
// consumer can see it. The indices live on separate cache lines (no false sharing), and each
// side keeps a private copy of the other's index to touch the shared line only when needed.
#include <atomic>
#include <cstddef>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace mint::core {

class SpscRing {
 public:
  // Room for `capacity_rows` rows of `width` doubles. Throws std::invalid_argument if either is 0.
  SpscRing(std::size_t capacity_rows, std::size_t width) : slots_(capacity_rows + 1), width_(width) {
    if (capacity_rows == 0 || width == 0)
      throw std::invalid_argument("SpscRing needs at least one row of at least one value");
    data_ = std::make_unique<double[]>(slots_ * width_);
  }
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer: copies `row` (width() values) in; false when full (nothing written).
  bool try_push(const double* row) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = advance(head);
    if (next == cached_tail_) {
      cached_tail_ = tail_.load(std::memory_order_acquire);
      if (next == cached_tail_) return false;
    }
    std::memcpy(&data_[head * width_], row, width_ * sizeof(double));
    head_.store(next, std::memory_order_release);
    return true;
  }

  // Consumer: copies the oldest row into `row` (width() values); false when empty.
  bool try_pop(double* row) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == cached_head_) {
      cached_head_ = head_.load(std::memory_order_acquire);
      if (tail == cached_head_) return false;
    }
    std::memcpy(row, &data_[tail * width_], width_ * sizeof(double));
    tail_.store(advance(tail), std::memory_order_release);
    return true;
  }

  std::size_t capacity() const noexcept { return slots_ - 1; }  // rows
  std::size_t width() const noexcept { return width_; }         // doubles per row
  // Rows queued now; exact only when neither side is active (for tests and reports).
  std::size_t size_approx() const noexcept {
    const std::size_t head = head_.load(std::memory_order_acquire);
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    return head >= tail ? head - tail : head + slots_ - tail;
  }

 private:
  static constexpr std::size_t kCacheLine = 64;

  std::size_t advance(std::size_t i) const noexcept { return i + 1 == slots_ ? 0 : i + 1; }

  // One slot stays empty so that head == tail means empty and head + 1 == tail means full.
  const std::size_t slots_;
  const std::size_t width_;
  std::unique_ptr<double[]> data_;

  alignas(kCacheLine) std::atomic<std::size_t> head_{0};  // next slot to write (producer)
  std::size_t cached_tail_ = 0;                           // producer's view of tail_
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};  // next slot to read (consumer)
  std::size_t cached_head_ = 0;                           // consumer's view of head_
  alignas(kCacheLine) char pad_[kCacheLine] = {};         // keeps tail_'s line to itself
};

}  // namespace mint::core
