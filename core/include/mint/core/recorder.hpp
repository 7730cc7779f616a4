#pragma once
// Writes the cycle's rows to a CSV file from a writer thread, so the cycle never waits on disk.
//
// The cycle thread push()es a row of doubles into a preallocated lock-free ring; a full ring
// drops the row and counts it. The writer thread formats rows with std::to_chars (shortest
// form that reads back to the same double; independent of the locale) and writes whole rows
// only, with write(2), at least every 100 ms (kFlushPeriodMs) and at close(). So a run that is
// killed (even SIGKILL) leaves a CSV that is complete up to its last flushed row, at most
// ~100 ms of rows behind. Data reaches the kernel, not necessarily the disk (no fsync).
//
// Speed (docs/performance.md): integral values below 1e15 are written by an integer path that
// gives the same text as std::to_chars, and each column remembers its last value and text, so a
// column that holds its value from one row to the next (flags, counters, held outputs: most of
// them) is copied instead of formatted again.
//
// Format: a header row with the column names exactly as given (quoted RFC-4180 style only if a
// name holds a comma, quote or line break), then one line per row, fields separated by ',',
// lines ended by '\n'. NaN is written as an empty field, which pandas.read_csv and numpy read
// back as NaN; infinities as "inf" / "-inf"; -0.0 as "-0".
#include <mint/core/spsc_ring.hpp>

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mint::core {

// How far the file may grow. Recording stops (once, with one call of on_stop, from the writer
// thread) when the next row would take the file past max_bytes, or when a flush finds less than
// min_free_bytes free on the file system; the rows after it are counted, not written, and the
// cycle goes on as before (push() still succeeds).
struct RecorderLimits {
  std::uint64_t max_bytes = 0;       // 0: no limit of its own
  std::uint64_t min_free_bytes = 0;  // 0: free space not watched
  std::function<void(const std::string& why)> on_stop;
};

// Rows handed, in order, to a consumer on the writer thread (never the cycle thread), besides the
// file or instead of it (write_file = false: no file is opened, nothing is formatted). An offline
// tool that only needs a few columns of a run (mint compare) keeps them in memory this way.
struct RowSink {
  std::function<void(const double* row)> on_row;
  bool write_file = true;
};

class Recorder {
 public:
  static constexpr int kFlushPeriodMs = 100;

  using Limits = RecorderLimits;
  struct FreeSpace {
    std::uint64_t available = 0, total = 0;  // bytes; 0 when statvfs fails
  };
  static FreeSpace free_space(const std::filesystem::path& dir) noexcept;
  // The defaults for a file in `dir`: half of its free space, and 5 % of the file system (at most
  // 1 GiB, at least 16 MiB) kept free.
  static Limits default_limits(const std::filesystem::path& dir);

  // Opens (truncates) the file, throwing std::runtime_error naming it on failure; writes the
  // header row (columns exactly as given; the caller puts "time_s" first); starts the writer.
  // Throws std::invalid_argument if `columns` is empty or queue_rows is 0.
  // With a sink that does not write the file, csv_file is not opened and the limits do not apply.
  Recorder(const std::filesystem::path& csv_file, std::vector<std::string> columns, std::size_t queue_rows = 16384,
           Limits limits = {}, RowSink sink = {});
  ~Recorder();  // close(), errors ignored (see error())
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Cycle thread (one producer): copies columns().size() values into the ring. Never blocks,
  // never allocates. False when the row was dropped (ring full, or after close()).
  bool push(const double* row) noexcept;

  // Offline runs, where every row matters more than timing: waits (sleeping in short steps)
  // until the ring has room. Same single producer as push(). False only after close().
  bool push_wait(const double* row) noexcept;

  // Drains every pushed row, writes, joins the writer, closes the file. Idempotent. Call it
  // from the thread that pushes, or after that thread stopped pushing.
  void close();

  std::uint64_t rows_written() const noexcept { return written_.load(std::memory_order_acquire); }
  std::uint64_t rows_dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  // Recording stopped by the Limits: rows taken from the ring but not written, and why.
  bool stopped_recording() const noexcept { return stopped_.load(std::memory_order_acquire); }
  std::uint64_t rows_not_recorded() const noexcept { return not_recorded_.load(std::memory_order_acquire); }
  std::uint64_t bytes_written() const noexcept { return bytes_.load(std::memory_order_acquire); }
  const Limits& limits() const noexcept { return limits_; }
  std::string stop_reason() const;

  // Empty, or the first write error (e.g. disk full); after one, rows are no longer written.
  std::string error() const;
  const std::filesystem::path& file() const noexcept { return file_; }
  const std::vector<std::string>& columns() const noexcept { return columns_; }

  // Tests only: while paused the writer takes nothing from the ring (a stalled consumer).
  void pause_writer_for_testing(bool paused) noexcept { paused_.store(paused, std::memory_order_release); }

  // One row as it appears in the file, without the line end (exposed for tests and tools).
  static void append_row(std::string& out, const double* row, std::size_t width);

  // Longest text of one number: "-2.2250738585072014e-308" has 24 characters.
  static constexpr std::size_t kMaxNumberChars = 24;
  // Writes `v` at `out` exactly as std::to_chars(first, last, v) (shortest round trip), except
  // NaN, which writes nothing; returns the end. `out` has room for kMaxNumberChars.
  static char* format_number(char* out, double v) noexcept;

  // Formats rows of a fixed width like append_row, reusing a column's text when its value has
  // the same bits as in the previous row. One per writer; not thread-safe.
  class RowFormatter {
   public:
    explicit RowFormatter(std::size_t width);
    // Writes one row (no line end) at `out`, which has room for max_row_chars(); returns the end.
    char* format(char* out, const double* row) noexcept;
    std::size_t max_row_chars() const noexcept { return cells_.size() * (kMaxNumberChars + 1); }

   private:
    struct Cell {
      std::uint64_t bits = 0;
      bool known = false;
      std::uint8_t size = 0;
      char text[kMaxNumberChars];
    };
    std::vector<Cell> cells_;
  };

 private:
  void writer_loop();
  bool write_out(const char* data, std::size_t size, std::uint64_t rows);
  void stop_recording(std::string why);  // writer thread

  std::filesystem::path file_;
  std::vector<std::string> columns_;
  SpscRing ring_;
  int fd_ = -1;
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<bool> accepting_{true};  // push() side: false after close() began
  std::atomic<bool> stopping_{false};  // writer side: drain and exit
  std::atomic<bool> paused_{false};
  Limits limits_;
  RowSink sink_;
  std::atomic<std::uint64_t> bytes_{0};  // in the file, header included
  std::atomic<bool> stopped_{false};
  std::atomic<std::uint64_t> not_recorded_{0};
  std::string stop_reason_;   // under mutex_
  mutable std::mutex mutex_;  // writer wake-up and error_; never taken by push()
  std::condition_variable wake_;
  std::string error_;
  bool closed_ = false;
  std::thread writer_;
};

}  // namespace mint::core
