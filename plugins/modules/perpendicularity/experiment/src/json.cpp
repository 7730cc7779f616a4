#include <mint/experiment/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace mint::experiment {

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "null";
  return std::string(buf, p);
}

JsonObject& JsonObject::number(const std::string& key, double value) {
  entries_.push_back({key, json_number(value), nullptr});
  return *this;
}
JsonObject& JsonObject::integer(const std::string& key, std::int64_t value) {
  entries_.push_back({key, std::to_string(value), nullptr});
  return *this;
}
JsonObject& JsonObject::text(const std::string& key, const std::string& value) {
  entries_.push_back({key, json_quote(value), nullptr});
  return *this;
}
JsonObject& JsonObject::boolean(const std::string& key, bool value) {
  entries_.push_back({key, value ? "true" : "false", nullptr});
  return *this;
}
JsonObject& JsonObject::null(const std::string& key) {
  entries_.push_back({key, "null", nullptr});
  return *this;
}
JsonObject& JsonObject::object(const std::string& key, const JsonObject& value) {
  entries_.push_back({key, {}, std::make_shared<JsonObject>(value)});
  return *this;
}
JsonObject& JsonObject::texts(const std::string& key, const std::vector<std::string>& values) {
  std::string list = "[";
  for (std::size_t i = 0; i < values.size(); ++i) list += (i ? ", " : "") + json_quote(values[i]);
  entries_.push_back({key, list + "]", nullptr});
  return *this;
}

void JsonObject::dump_to(std::string& out, int indent, int depth) const {
  if (entries_.empty()) {
    out += "{}";
    return;
  }
  const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
  const std::string close_pad(static_cast<std::size_t>(indent * depth), ' ');
  out += "{\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& e = entries_[i];
    out += pad + json_quote(e.key) + ": ";
    if (e.child) e.child->dump_to(out, indent, depth + 1);
    else out += e.literal;
    out += i + 1 < entries_.size() ? ",\n" : "\n";
  }
  out += close_pad + "}";
}

std::string JsonObject::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out + "\n";
}

}  // namespace mint::experiment
