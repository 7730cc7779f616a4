#pragma once
// A small ordered JSON object builder for metrics.json (keys keep their insertion order; NaN and
// infinities become null, as JSON has no such numbers).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mint::experiment {

class JsonObject {
 public:
  JsonObject& number(const std::string& key, double value);
  JsonObject& integer(const std::string& key, std::int64_t value);
  JsonObject& text(const std::string& key, const std::string& value);
  JsonObject& boolean(const std::string& key, bool value);
  JsonObject& null(const std::string& key);
  JsonObject& object(const std::string& key, const JsonObject& value);
  JsonObject& texts(const std::string& key, const std::vector<std::string>& values);
  std::string dump(int indent = 2) const;
  bool empty() const noexcept { return entries_.empty(); }

 private:
  struct Entry {
    std::string key;
    std::string literal;                // already formatted, when not an object
    std::shared_ptr<JsonObject> child;  // when an object
  };
  void dump_to(std::string& out, int indent, int depth) const;
  std::vector<Entry> entries_;
};

std::string json_quote(const std::string& s);
std::string json_number(double v);  // shortest round-trip form; "null" when not finite

}  // namespace mint::experiment
