#include "event_file.hpp"

#include <mint/core/event_queue.hpp>

#include <nlohmann/json.hpp>

namespace mint::core {

EventFile::EventFile(const std::filesystem::path& file) : out_(file, std::ios::trunc) {}

void EventFile::write(const sdk::Event& e) {
  sdk::Event text_only = e;
  text_only.source = "";  // the message without "source: " in front
  const nlohmann::json line = {{"t_s", static_cast<double>(e.stamp_ns) * 1e-9},
                               {"level", EventQueue::level_name(e.level)},
                               {"source", e.source ? e.source : ""},
                               {"message", EventQueue::format_message(text_only)}};
  out_ << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace mint::core
