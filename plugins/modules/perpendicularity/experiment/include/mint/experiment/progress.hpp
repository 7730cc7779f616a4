#pragma once
// A one-line progress bar for a terminal, redrawn in place with '\r'. Call it from a slow thread
// (the run's monitor), never from the cycle: it formats text and writes to a stream.
#include <chrono>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>

namespace mint::experiment {

// "[##########..........]  50.0%  300.0/600.0 s  detail" (width = number of bar cells).
std::string render_progress_line(double done, double total, int width, std::string_view unit, std::string_view detail);

// True when `stream` (stdout, stderr) is a terminal.
bool is_terminal(std::FILE* stream);

class ProgressBar {
 public:
  // Draws only when `enabled` (by default: when stderr is a terminal). `min_interval` limits
  // redraws so that a fast offline run does not spend its time printing.
  ProgressBar(std::ostream& out, double total, std::string unit = "s", bool enabled = is_terminal(stderr),
              std::chrono::milliseconds min_interval = std::chrono::milliseconds(100));
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar();

  void update(double done, std::string_view detail = {});  // redraws when due
  void finish(std::string_view detail = {});               // final line and newline (once)
  bool enabled() const noexcept { return enabled_; }

 private:
  void draw(double done, std::string_view detail);
  std::ostream& out_;
  double total_;
  std::string unit_;
  bool enabled_, finished_ = false;
  std::chrono::milliseconds min_interval_;
  std::chrono::steady_clock::time_point last_draw_{};
  double last_done_ = 0.0;
  std::size_t last_length_ = 0;
};

}  // namespace mint::experiment
