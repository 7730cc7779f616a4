#include <mint/core/recorder.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace mint::core {

namespace {

constexpr std::size_t kWriteChunkBytes = 1 << 20;           // write out early when this much is formatted
constexpr auto kPollPeriod = std::chrono::milliseconds(5);  // writer looks at the ring this often

std::string csv_field(const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
  std::string quoted = "\"";
  for (char c : name) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

// Writes all of `data`, resuming after partial writes and signals; false on error (errno set).
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

char* Recorder::format_number(char* out, double v) noexcept {
  if (std::isnan(v)) return out;  // empty field: read back as NaN
  // Integral values below 1e15 are exact, and their shortest round-trip digits are their own
  // significant digits, so the text is known without the general algorithm: fixed notation,
  // unless scientific is strictly shorter (std::to_chars resolves a tie in favour of fixed).
  if (v > -1e15 && v < 1e15) {
    const auto i = static_cast<std::int64_t>(v);
    if (static_cast<double>(i) == v) {
      if (std::signbit(v)) *out++ = '-';  // also "-0" for -0.0
      std::uint64_t u = i < 0 ? static_cast<std::uint64_t>(-i) : static_cast<std::uint64_t>(i);
      char digits[16];
      int d = 0, trailing_zeros = 0;
      bool nonzero_seen = false;
      do {
        const char c = static_cast<char>('0' + u % 10);
        if (!nonzero_seen && c == '0' && u >= 10) ++trailing_zeros;
        else nonzero_seen = true;
        digits[d++] = c;
        u /= 10;
      } while (u != 0);
      const int significant = d - trailing_zeros;
      const int scientific = significant + (significant > 1 ? 1 : 0) + 4;  // d.ddd + "e+XX"
      if (d <= scientific) {
        while (d > 0) *out++ = digits[--d];
        return out;
      }
      if (std::signbit(v)) --out;  // the general path writes the sign itself
    }
  }
  const auto [end, ec] = std::to_chars(out, out + kMaxNumberChars, v);
  return ec == std::errc() ? end : out;
}

void Recorder::append_row(std::string& out, const double* row, std::size_t width) {
  char field[kMaxNumberChars];
  for (std::size_t i = 0; i < width; ++i) {
    if (i) out += ',';
    out.append(field, format_number(field, row[i]));
  }
}

Recorder::RowFormatter::RowFormatter(std::size_t width) : cells_(width) {}

char* Recorder::RowFormatter::format(char* out, const double* row) noexcept {
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (i) *out++ = ',';
    std::uint64_t bits;
    std::memcpy(&bits, &row[i], sizeof bits);
    Cell& c = cells_[i];
    if (!c.known || c.bits != bits) {
      c.size = static_cast<std::uint8_t>(format_number(c.text, row[i]) - c.text);
      c.bits = bits;
      c.known = true;
    }
    std::memcpy(out, c.text, c.size);
    out += c.size;
  }
  return out;
}

Recorder::FreeSpace Recorder::free_space(const std::filesystem::path& dir) noexcept {
  struct statvfs st {};
  if (::statvfs(dir.c_str(), &st) != 0) return {};
  const std::uint64_t unit = st.f_frsize ? st.f_frsize : st.f_bsize;
  return {static_cast<std::uint64_t>(st.f_bavail) * unit, static_cast<std::uint64_t>(st.f_blocks) * unit};
}

Recorder::Limits Recorder::default_limits(const std::filesystem::path& dir) {
  const FreeSpace fs = free_space(dir);
  Limits l;
  if (fs.total == 0) return l;  // unknown file system: nothing to base a limit on
  l.max_bytes = std::max<std::uint64_t>(fs.available / 2, 1);
  l.min_free_bytes = std::clamp<std::uint64_t>(fs.total / 20, 16ull << 20, 1ull << 30);
  return l;
}

Recorder::Recorder(const std::filesystem::path& csv_file, std::vector<std::string> columns, std::size_t queue_rows,
                   Limits limits, RowSink sink)
    : file_(csv_file),
      columns_(std::move(columns)),
      ring_(queue_rows == 0 ? throw std::invalid_argument("Recorder queue_rows must be at least 1") : queue_rows,
            columns_.empty() ? throw std::invalid_argument("Recorder needs at least one column") : columns_.size()),
      limits_(std::move(limits)),
      sink_(std::move(sink)) {
  if (!sink_.write_file) {
    limits_ = {};
    writer_ = std::thread([this] { writer_loop(); });
    return;
  }
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + file_.string() + " for writing: " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) header += ',';
    header += csv_field(columns_[i]);
  }
  header += '\n';
  if (!write_all(fd_, header.data(), header.size())) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot write " + file_.string() + ": " + why);
  }
  bytes_.store(header.size(), std::memory_order_release);
  try {
    writer_ = std::thread([this] { writer_loop(); });
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

Recorder::~Recorder() {
  try {
    close();
  } catch (...) {
  }
}

bool Recorder::push(const double* row) noexcept {
  if (!accepting_.load(std::memory_order_relaxed) || !ring_.try_push(row)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;
}

bool Recorder::push_wait(const double* row) noexcept {
  while (accepting_.load(std::memory_order_relaxed)) {
    if (ring_.try_push(row)) return true;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  dropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

bool Recorder::write_out(const char* data, std::size_t size, std::uint64_t rows) {
  if (size == 0) return true;
  bool ok;
  {
    std::lock_guard lock(mutex_);
    ok = error_.empty();
  }
  if (ok && !write_all(fd_, data, size)) {
    std::lock_guard lock(mutex_);
    error_ = "cannot write " + file_.string() + ": " + std::strerror(errno);
    ok = false;
  }
  if (ok) {
    bytes_.fetch_add(size, std::memory_order_release);
    written_.fetch_add(rows, std::memory_order_release);
  }
  return ok;
}

void Recorder::stop_recording(std::string why) {
  if (stopped_.load(std::memory_order_relaxed)) return;
  {
    std::lock_guard lock(mutex_);
    stop_reason_ = why;
  }
  stopped_.store(true, std::memory_order_release);
  if (limits_.on_stop) limits_.on_stop(why);
}

std::string Recorder::stop_reason() const {
  std::lock_guard lock(mutex_);
  return stop_reason_;
}

void Recorder::writer_loop() {
  using clock = std::chrono::steady_clock;
  std::vector<double> row(columns_.size());
  RowFormatter formatter(columns_.size());
  // One chunk plus room for the longest row: a row is formatted in place, never split.
  std::vector<char> buffer(kWriteChunkBytes + formatter.max_row_chars() + 1);
  std::size_t used = 0;
  std::uint64_t buffered_rows = 0;
  auto last_flush = clock::now();
  const auto flush_period = std::chrono::milliseconds(kFlushPeriodMs);
  const std::filesystem::path dir = file_.has_parent_path() ? file_.parent_path() : std::filesystem::path(".");
  auto flush = [&] {
    if (used > 0 && limits_.min_free_bytes > 0 && !stopped_.load(std::memory_order_relaxed)) {
      const FreeSpace fs = free_space(dir);
      if (fs.total > 0 && fs.available < limits_.min_free_bytes + used) {
        not_recorded_.fetch_add(buffered_rows, std::memory_order_release);
        stop_recording("the file system of " + dir.string() + " has " + std::to_string(fs.available >> 20) +
                       " MiB free, less than the " + std::to_string(limits_.min_free_bytes >> 20) + " MiB kept free");
        used = 0;
        buffered_rows = 0;
      }
    }
    write_out(buffer.data(), used, buffered_rows);
    used = 0;
    buffered_rows = 0;
    last_flush = clock::now();
  };

  for (;;) {
    // Read the stop flag before draining: rows pushed before close() are then all visible.
    const bool stopping = stopping_.load(std::memory_order_acquire);
    while (!paused_.load(std::memory_order_acquire) && ring_.try_pop(row.data())) {
      if (sink_.on_row) sink_.on_row(row.data());
      if (!sink_.write_file) {
        written_.fetch_add(1, std::memory_order_release);
        continue;
      }
      if (stopped_.load(std::memory_order_relaxed)) {
        not_recorded_.fetch_add(1, std::memory_order_release);
        continue;
      }
      char* end = formatter.format(buffer.data() + used, row.data());
      *end++ = '\n';
      const auto row_end = static_cast<std::size_t>(end - buffer.data());
      if (limits_.max_bytes > 0 && bytes_.load(std::memory_order_relaxed) + row_end > limits_.max_bytes) {
        // This row would take the file past its limit: write what is complete, then no more.
        flush();
        not_recorded_.fetch_add(1, std::memory_order_release);
        stop_recording("run.csv reached record.max_bytes (" + std::to_string(limits_.max_bytes) + " bytes)");
        continue;
      }
      used = row_end;
      ++buffered_rows;
      if (used >= kWriteChunkBytes || clock::now() - last_flush >= flush_period) flush();
    }
    if (stopping) break;
    if (clock::now() - last_flush >= flush_period) flush();
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, kPollPeriod, [this] { return stopping_.load(std::memory_order_acquire); });
  }
  flush();
}

void Recorder::close() {
  if (closed_) return;
  closed_ = true;
  accepting_.store(false, std::memory_order_relaxed);
  paused_.store(false, std::memory_order_release);  // ordered before stopping_: the drain is complete
  {
    std::lock_guard lock(mutex_);
    stopping_.store(true, std::memory_order_release);
  }
  wake_.notify_all();
  if (writer_.joinable()) writer_.join();
  if (fd_ >= 0 && ::close(fd_) != 0) {
    std::lock_guard lock(mutex_);
    if (error_.empty()) error_ = "cannot close " + file_.string() + ": " + std::strerror(errno);
  }
  fd_ = -1;
}

std::string Recorder::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace mint::core
