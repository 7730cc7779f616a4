#pragma once
// events.jsonl in the run folder: every event of the run (the robot's link, faults, interlock
// holds, what plugins post through CreateContext::events), one JSON object a line, written by
// the housekeeping thread as it drains the queue (never by the cycle). sdk::RunDirectory::events()
// reads it back.
#include <mint/sdk/events.hpp>

#include <filesystem>
#include <fstream>

namespace mint::core {

inline constexpr const char* kEventsFile = "events.jsonl";

class EventFile {
 public:
  explicit EventFile(const std::filesystem::path& file);
  // {"t_s": 1.236, "level": "warn", "source": "perp", "message": "sensor S2 stale ..."}
  void write(const sdk::Event& e);
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

}  // namespace mint::core
