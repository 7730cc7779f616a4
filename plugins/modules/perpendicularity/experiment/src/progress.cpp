#include <mint/experiment/progress.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace mint::experiment {

std::string render_progress_line(double done, double total, int width, std::string_view unit, std::string_view detail) {
  const double fraction = total > 0.0 && std::isfinite(done) ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  const int cells = std::max(1, width);
  const int filled = static_cast<int>(std::floor(fraction * cells + 1e-9));
  std::string line = "[";
  line.append(static_cast<std::size_t>(filled), '#');
  line.append(static_cast<std::size_t>(cells - filled), '.');
  char buf[96];
  std::snprintf(buf, sizeof buf, "] %5.1f%%  %.1f/%.1f %.*s", fraction * 100.0, std::isfinite(done) ? done : 0.0, total,
                static_cast<int>(unit.size()), unit.data());
  line += buf;
  if (!detail.empty()) {
    line += "  ";
    line += detail;
  }
  return line;
}

bool is_terminal(std::FILE* stream) { return stream && ::isatty(::fileno(stream)) == 1; }

ProgressBar::ProgressBar(std::ostream& out, double total, std::string unit, bool enabled,
                         std::chrono::milliseconds min_interval)
    : out_(out), total_(total), unit_(std::move(unit)), enabled_(enabled), min_interval_(min_interval) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && !finished_) finish();
}

void ProgressBar::update(double done, std::string_view detail) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (last_length_ != 0 && now - last_draw_ < min_interval_) return;
  last_draw_ = now;
  draw(done, detail);
}

void ProgressBar::finish(std::string_view detail) {
  if (!enabled_ || finished_) return;
  draw(std::max(last_done_, total_), detail);
  out_ << '\n' << std::flush;
  finished_ = true;
}

void ProgressBar::draw(double done, std::string_view detail) {
  last_done_ = done;
  const std::string line = render_progress_line(done, total_, 30, unit_, detail);
  out_ << '\r' << line;
  // Blank what a longer previous line left behind.
  if (line.size() < last_length_) out_ << std::string(last_length_ - line.size(), ' ');
  out_ << std::flush;
  last_length_ = line.size();
}

}  // namespace mint::experiment
