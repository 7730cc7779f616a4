// The live view's telemetry path: frames, their store, the telemetry thread, the PlotJuggler
// datagrams (telemetry.hpp; the HTTP server is telemetry_http.cpp).
#include <mint/core/telemetry.hpp>

#include <mint/core/realtime.hpp>
#include <mint/core/recorder.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <arpa/inet.h>
#include <netdb.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

namespace mint::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr auto kPollPeriod = std::chrono::milliseconds(5);
constexpr double kP99WindowS = 10.0;

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[Recorder::kMaxNumberChars];
  out.append(buf, Recorder::format_number(buf, v));
}

void append_array(std::string& out, const char* key, const std::vector<double>& v) {
  out += ",\"";
  out += key;
  out += "\":[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    append_number(out, v[i]);
  }
  out += ']';
}

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", u);
      out += esc;
    } else {
      out += c;
    }
  }
  out += '"';
}

}  // namespace

// --- FrameBuilder

FrameBuilder::FrameBuilder(std::size_t width, double interval_s) : width_(width), interval_s_(interval_s) {
  if (width == 0 || !(interval_s > 0)) throw std::invalid_argument("FrameBuilder needs a width and an interval");
  for (Frame* f : {&open_, &done_}) {
    f->last.assign(width, kNaN);
    f->lo.assign(width, kNaN);
    f->hi.assign(width, kNaN);
  }
}

void FrameBuilder::start(const double* row) {
  open_.rows = 0;
  std::fill(open_.lo.begin(), open_.lo.end(), kNaN);
  std::fill(open_.hi.begin(), open_.hi.end(), kNaN);
  // Intervals on a grid of run time: frame k covers [k, k+1) * interval.
  interval_end_ = (std::floor(row[0] / interval_s_) + 1) * interval_s_;
}

bool FrameBuilder::add(const double* row) {
  bool closed = false;
  if (open_.rows > 0 && !(row[0] < interval_end_)) closed = flush();
  if (open_.rows == 0) start(row);
  for (std::size_t i = 0; i < width_; ++i) {
    const double v = row[i];
    open_.last[i] = v;
    if (std::isnan(v)) continue;
    if (std::isnan(open_.lo[i]) || v < open_.lo[i]) open_.lo[i] = v;
    if (std::isnan(open_.hi[i]) || v > open_.hi[i]) open_.hi[i] = v;
  }
  open_.t = row[0];
  ++open_.rows;
  return closed;
}

bool FrameBuilder::flush() {
  if (open_.rows == 0) return false;
  std::swap(open_, done_);
  open_.rows = 0;
  return true;
}

std::string frame_json(const Frame& f) {
  std::string out;
  out.reserve(32 + f.last.size() * 3 * 12);
  out += "{\"t\":";
  append_number(out, f.t);
  out += ",\"rows\":";
  out += std::to_string(f.rows);
  append_array(out, "v", f.last);
  append_array(out, "lo", f.lo);
  append_array(out, "hi", f.hi);
  out += '}';
  return out;
}

// --- FrameStore

FrameStore::FrameStore(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void FrameStore::publish(std::string frame) {
  {
    std::lock_guard lock(mutex_);
    frames_.push_back(std::move(frame));
    if (frames_.size() > capacity_) frames_.pop_front();
    ++latest_;
  }
  cv_.notify_all();
}

void FrameStore::end() {
  {
    std::lock_guard lock(mutex_);
    ended_ = true;
  }
  cv_.notify_all();
}

std::uint64_t FrameStore::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

FrameStore::Batch FrameStore::next(std::uint64_t& after, std::chrono::milliseconds wait, std::size_t max) const {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, wait, [&] { return latest_ > after || ended_; });
  Batch b;
  const std::uint64_t oldest = latest_ + 1 - frames_.size();  // sequence number of frames_.front()
  std::uint64_t from = std::max(after + 1, oldest);           // a client that fell behind skips ahead
  for (std::uint64_t s = from; s <= latest_ && b.frames.size() < max; ++s) {
    b.frames.push_back(frames_[static_cast<std::size_t>(s - oldest)]);
    after = s;
  }
  b.ended = ended_ && after >= latest_;
  return b;
}

ThreadScheduling current_thread_scheduling() noexcept {
  ThreadScheduling s;
  sched_param p{};
  int policy = 0;
  if (pthread_getschedparam(pthread_self(), &policy, &p) == 0) {
    s.policy = policy;
    s.priority = p.sched_priority;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) == 0) s.cpus = CPU_COUNT(&set);
  return s;
}

// --- PlotJuggler

std::vector<std::string> plotjuggler_datagrams(const std::vector<std::string>& columns, const Frame& f,
                                               std::size_t max_bytes) {
  std::vector<std::string> out;
  std::string head = "{\"t\":";
  append_number(head, std::isfinite(f.t) ? f.t : 0.0);
  std::string dg = head, group, field;
  std::string open_group;  // instance of the group open in dg
  auto close = [&] {
    if (!open_group.empty()) dg += '}';
    dg += '}';
    out.push_back(std::move(dg));
    dg = head;
    open_group.clear();
  };
  for (std::size_t i = 1; i < columns.size() && i < f.last.size(); ++i) {
    const double v = f.last[i];
    if (!std::isfinite(v)) continue;
    const std::string& name = columns[i];
    const auto dot = name.find('.');
    const std::string_view inst =
        dot == std::string::npos ? std::string_view(name) : std::string_view(name).substr(0, dot);
    const std::string_view rest =
        dot == std::string::npos ? std::string_view("value") : std::string_view(name).substr(dot + 1);
    field.clear();
    append_json_string(field, rest);
    field += ':';
    append_number(field, v);
    group.clear();
    if (open_group != inst) {
      if (!open_group.empty()) group += '}';
      group += ',';
      append_json_string(group, inst);
      group += ":{";
    } else {
      group += ',';
    }
    // The datagram with this field, its group and the closing braces.
    if (dg.size() != head.size() && dg.size() + group.size() + field.size() + 2 > max_bytes) {
      close();
      group.clear();
      group += ',';
      append_json_string(group, inst);
      group += ":{";
    }
    if (head.size() + group.size() + field.size() + 2 > max_bytes) continue;  // a name too long to send
    dg += group;
    dg += field;
    open_group = std::string(inst);
  }
  if (dg.size() != head.size() || out.empty()) close();
  return out;
}

// --- Telemetry

namespace {

std::vector<std::string> with_extras(std::vector<std::string> columns) {
  if (columns.empty() || columns.front() != "time_s")
    throw std::invalid_argument("Telemetry: the first column must be time_s");
  columns.insert(columns.end(), {"telemetry.cycle_p99_us", "telemetry.overruns", "telemetry.dropped"});
  return columns;
}

int open_udp(const LiveConfig& live) {
  if (live.plotjuggler_port <= 0) return -1;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const std::string port = std::to_string(live.plotjuggler_port);
  const std::string where = live.plotjuggler_host + ":" + port;
  if (const int rc = getaddrinfo(live.plotjuggler_host.c_str(), port.c_str(), &hints, &res); rc != 0)
    throw std::runtime_error("live.plotjuggler " + where + ": " + gai_strerror(rc));
  int fd = -1;
  for (addrinfo* a = res; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  const int err = errno;
  freeaddrinfo(res);
  if (fd < 0) throw std::runtime_error("live.plotjuggler " + where + ": " + std::strerror(err));
  return fd;
}

}  // namespace

Telemetry::Telemetry(std::vector<std::string> columns, TelemetrySetup setup)
    : frame_columns_(with_extras(std::move(columns))),
      setup_(std::move(setup)),
      ring_(std::max<std::size_t>(setup_.ring_rows, 1), frame_columns_.size() - 3),
      cycle_col_(std::find(frame_columns_.begin(), frame_columns_.end(), "core.cycle_us") - frame_columns_.begin()),
      store_(static_cast<std::size_t>(std::ceil(setup_.history_s * setup_.live.rate_hz))) {
  if (cycle_col_ >= frame_columns_.size() - 3) cycle_col_ = std::string::npos;
  udp_fd_ = open_udp(setup_.live);
  try {
    if (setup_.live.dashboard) {
      DashboardContent content;
      content.meta = setup_.meta;
      content.meta["mode"] = "live";
      content.meta["columns"] = frame_columns_;
      content.meta["rate_hz"] = setup_.live.rate_hz;
      content.meta["history_s"] = setup_.history_s;
      content.live = &store_;
      content.log = &log_;
      content.host_names = setup_.live.host_names;
      content.token = setup_.token;
      server_ = std::make_unique<DashboardServer>(setup_.live.host, setup_.live.port, setup_.live.max_clients,
                                                  std::move(content));
    }
    thread_ = std::thread([this] { loop(); });
  } catch (...) {
    if (server_) server_->stop();
    if (udp_fd_ >= 0) ::close(udp_fd_);
    throw;
  }
}

Telemetry::~Telemetry() {
  try {
    stop();
  } catch (...) {
  }
}

ThreadScheduling Telemetry::telemetry_thread() const noexcept {
  return {sched_policy_.load(std::memory_order_acquire), sched_priority_.load(std::memory_order_acquire),
          sched_cpus_.load(std::memory_order_acquire)};
}

void Telemetry::emit(const Frame& f) {
  frames_.fetch_add(1, std::memory_order_relaxed);
  if (server_) store_.publish(frame_json(f));
  if (udp_fd_ >= 0) {
    for (const std::string& d : plotjuggler_datagrams(frame_columns_, f)) {
      // Non-blocking: a full socket buffer loses the datagram, as UDP may anyway.
      if (::send(udp_fd_, d.data(), d.size(), MSG_DONTWAIT | MSG_NOSIGNAL) == static_cast<ssize_t>(d.size()))
        datagrams_.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

void Telemetry::loop() {
  pthread_setname_np(pthread_self(), "mint-telemetry");
  apply_normal_scheduling();
  const ThreadScheduling s = current_thread_scheduling();
  sched_policy_.store(s.policy, std::memory_order_release);
  sched_priority_.store(s.priority, std::memory_order_release);
  sched_cpus_.store(s.cpus, std::memory_order_release);

  const std::size_t in_width = ring_.width();
  const std::size_t width = frame_columns_.size();
  std::vector<double> row(width, kNaN);
  FrameBuilder builder(width, 1.0 / setup_.live.rate_hz);
  const double period_us = static_cast<double>(setup_.period_ns) * 1e-3;
  // The cycle times of the last 10 s of ticks, for a running p99.
  const std::size_t window =
      std::max<std::size_t>(16, static_cast<std::size_t>(kP99WindowS / (static_cast<double>(setup_.period_ns) * 1e-9)));
  std::vector<double> cycle_us(window, kNaN), sorted;
  sorted.reserve(window);
  std::size_t cycle_next = 0, cycle_count = 0;
  std::uint64_t overruns = 0;
  double p99 = kNaN;
  auto update_p99 = [&] {
    sorted.assign(cycle_us.begin(), cycle_us.begin() + static_cast<std::ptrdiff_t>(cycle_count));
    if (sorted.empty()) return;
    const auto k = static_cast<std::ptrdiff_t>(std::ceil(0.99 * static_cast<double>(sorted.size())) - 1);
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    p99 = sorted[static_cast<std::size_t>(k)];
  };
  for (;;) {
    const bool stopping = stopping_.load(std::memory_order_acquire);
    bool any = false;
    while (!paused_.load(std::memory_order_acquire) && ring_.try_pop(row.data())) {
      any = true;
      rows_.fetch_add(1, std::memory_order_relaxed);
      if (cycle_col_ != std::string::npos && std::isfinite(row[cycle_col_])) {
        cycle_us[cycle_next] = row[cycle_col_];
        cycle_next = (cycle_next + 1) % window;
        cycle_count = std::min(cycle_count + 1, window);
        if (row[cycle_col_] > period_us) ++overruns;
      }
      row[in_width] = p99;
      row[in_width + 1] = static_cast<double>(overruns);
      row[in_width + 2] = static_cast<double>(dropped_.load(std::memory_order_relaxed));
      if (builder.add(row.data())) {
        update_p99();
        emit(builder.frame());
      }
    }
    if (stopping) break;
    if (!any) std::this_thread::sleep_for(kPollPeriod);
  }
  if (builder.flush()) emit(builder.frame());
  store_.end();
}

void Telemetry::stop() {
  if (stopped_) return;
  stopped_ = true;
  accepting_.store(false, std::memory_order_relaxed);
  paused_.store(false, std::memory_order_release);
  stopping_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();  // the last frames are published and the store ended
  if (server_) {
    // Let the streams deliver them and the end event (a client that does not read is cut off by
    // its write timeout anyway), then stop.
    for (int i = 0; i < 100 && server_->streams() > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    server_->stop();
  }
  if (udp_fd_ >= 0) ::close(udp_fd_);
  udp_fd_ = -1;
}

}  // namespace mint::core
