#pragma once
// A typed, path-aware, read-only view of a plugin's YAML block.
//
// Every accessor that finds a problem throws ConfigError whose message names the file, line,
// column and the key's full path, e.g.
//   configs/prototype_sim.yaml:14:22: modules[0].params.sensors[1].pose.xyz_mm: expected a list of 3 numbers
// Params are read while a plugin is being created (never in the cycle), inside the plugin's
// factory, which turns a ConfigError into an error message for the loader: nothing throws
// across the plugin boundary.
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mint::sdk {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string key_path, std::string what);
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }      // 1-based; 0 when unknown
  int column() const noexcept { return column_; }  // 1-based; 0 when unknown
  const std::string& key_path() const noexcept { return key_path_; }
  const std::string& problem() const noexcept { return problem_; }
  // The same place and problem with another text (a host adding who reported it).
  ConfigError(const ConfigError& located, const std::string& text);

 private:
  std::string file_, key_path_, problem_;
  int line_, column_;
};

// The place an error line starts with, written and read in one place so that hosts can insert
// an instance's name after it. override_place: `--set PATH=VALUE`, shell-quoted as a whole
// (`--set 'PATH=VALUE'`, a quote inside as '\'') when VALUE holds ": " or a quote.
// place_length: the length of a line's leading "FILE:LINE:COL: " or override_place() and ": ";
// 0 when the line starts with neither.
std::string override_place(std::string_view path, std::string_view value);
std::size_t place_length(std::string_view line) noexcept;

// Several configuration errors found in one pass (`mint check` reports them all): what() is one
// located line per error, in the order found; file(), line() ... are the first one's.
class ConfigErrorList : public ConfigError {
 public:
  explicit ConfigErrorList(std::vector<ConfigError> errors);  // at least one
  const std::vector<ConfigError>& errors() const noexcept { return errors_; }

 private:
  std::vector<ConfigError> errors_;
};

// Runs independent checks and keeps going after a ConfigError, so that one pass finds every
// problem: collect([&] { ... }) for each, then throw_if_any().
class ConfigErrorCollector {
 public:
  template <class F>
  void collect(F&& check) {
    try {
      check();
    } catch (const ConfigErrorList& e) {
      errors_.insert(errors_.end(), e.errors().begin(), e.errors().end());
    } catch (const ConfigError& e) {
      errors_.push_back(e);
    }
  }
  bool empty() const noexcept { return errors_.empty(); }
  const std::vector<ConfigError>& errors() const noexcept { return errors_; }
  // Nothing when no check failed; the ConfigError itself when one did; a ConfigErrorList otherwise.
  void throw_if_any() const;

 private:
  std::vector<ConfigError> errors_;
};

namespace detail {
struct ParamsNode;
}

// Declared parameters of a plugin (its schema), written as a static table by the plugin.
enum class ParamType : std::uint8_t { number, integer, boolean, string, number_list, map, list, any };

//   {key, type, required, unit, default_value, help, min, max}
// `default_value` is the value of an omitted key, written as YAML ("2", "0.5", "true",
// "ImFree", "[0, 0, 0]"); nullptr: none (the key is required, or its absence means something of
// its own, e.g. "no limit"). It is checked like a configured value (type, range) and listed by
// `mint plugins --schema`; help text does not repeat it.
struct ParamSpec {
  const char* key;
  ParamType type;
  bool required;
  const char* unit;           // "mm", "deg", "" ...
  const char* default_value;  // YAML text, or nullptr
  const char* help;           // one line
  double min = -1e300;        // for number/integer/number_list
  double max = 1e300;
};

class Params {
 public:
  Params();  // an empty map, located nowhere (for plugins created in tests)
  static Params parse(std::string_view yaml_text, std::string file_name = "<string>");
  static Params load_file(const std::string& path);  // throws ConfigError if unreadable/invalid

  // Shape
  bool is_map() const;
  bool is_list() const;
  bool is_scalar() const;
  bool is_null() const;      // absent or explicit null
  std::size_t size() const;  // entries of a map or list
  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;  // in file order

  // Required values: throw if missing or of the wrong type. With a schema attached
  // (with_schema(); the host attaches the plugin's own to CreateContext::params), a key the block
  // omits reads as its ParamSpec::default_value, so a plugin writes each default once:
  //   {"servo_lag_ms", ParamType::number, false, "ms", "0", "first-order lag", 0, 1e4}
  //   servo_lag_ms_ = p.number("servo_lag_ms");   // 0 unless the config says otherwise
  double number(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::string string(std::string_view key) const;
  std::vector<double> numbers(std::string_view key) const;  // a list of numbers
  // A file name, resolved relative to the directory of the config file that holds it
  // (absolute paths and values from the command line are kept as they are).
  std::string file_path(std::string_view key) const;
  template <std::size_t N>
  std::array<double, N> numbers(std::string_view key) const {
    const auto v = numbers(key);
    if (v.size() != N)
      fail(key, "expected a list of " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }
  // Required number checked against [min, max].
  double number_in(std::string_view key, double min, double max) const;
  // A string that must be one of `options`: its index there. Otherwise throws, located at the
  // value: "expected host or internal, got 'hots'".
  std::size_t choice(std::string_view key, std::initializer_list<std::string_view> options) const;

  // Optional values: the fallback when the key is absent; throw if present with a wrong type.
  // For keys without a schema default (nested blocks, for instance). Asking for a fallback of a
  // key whose schema has a default is a mistake in the plugin (two defaults): it throws.
  double number_or(std::string_view key, double fallback) const;
  std::int64_t integer_or(std::string_view key, std::int64_t fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string_or(std::string_view key, std::string fallback) const;

  // Children
  Params child(std::string_view key) const;              // required map (or any node)
  Params child_or_empty(std::string_view key) const;     // an empty map when absent
  Params at(std::size_t index) const;                    // element of a list
  std::vector<Params> list(std::string_view key) const;  // required list

  // This node as a scalar (for list elements)
  double as_number() const;
  std::string as_string() const;

  // The map this node is a value of (for a plugin's `params:`, its entry `{name, plugin,
  // params}`), or this node at the top of the file.
  Params enclosing() const;

  // Where this node is: "file:line:column", and its key path ("modules[0].params").
  std::string where() const;
  const std::string& path() const;
  const std::string& file() const;
  int line() const;
  int column() const;

  // Fail with this node's location (key empty) or a child key's location.
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

  // This block with a schema attached: absent keys read as the schema's defaults (see number()).
  // has(), keys(), size() and to_yaml() still describe what the file holds. Children are
  // blocks of their own, without the schema. The table must outlive the Params (a plugin's
  // static kParams does).
  Params with_schema(const ParamSpec* specs, std::size_t count) const;
  template <std::size_t N>
  Params with_schema(const ParamSpec (&specs)[N]) const {
    return with_schema(specs, N);
  }
  // The schema entry of `key`, or nullptr (no schema attached, or the key is not in it).
  const ParamSpec* spec(std::string_view key) const;
  // The key is absent and the schema gives it a default.
  bool is_default(std::string_view key) const;

  // Keys that exist here but are not in `allowed`: throws ConfigError for one, ConfigErrorList
  // naming each when there are several.
  void reject_unknown_keys(const std::vector<std::string_view>& allowed) const;

  std::string to_yaml() const;  // the block as YAML text (for summaries and echo)

  // For the core: the underlying node (a YAML::Node*) and a way to wrap one.
  const void* native() const;
  static Params wrap(const void* yaml_node, std::string file, std::string path);
  // This block, knowing which key paths came from the command line (`--set path=value`, the
  // path as key.sub[2].x): an error at or below one of them names "--set path=value" instead of
  // a place in the file. Children inherit it.
  Params with_overrides(std::vector<std::pair<std::string, std::string>> path_value) const;

 private:
  explicit Params(std::shared_ptr<const detail::ParamsNode> n);
  std::shared_ptr<const detail::ParamsNode> node_;
};

const char* to_string(ParamType t) noexcept;

// What is wrong with a schema entry's default: "" when it is fine (or there is none), else e.g.
// "default '200': value 200 out of range [1, 100]". A required key may not have a default.
std::string default_problem(const ParamSpec& spec);

// Checks a block against a schema: unknown key, missing required key, wrong type, value out of
// range, and every default of the schema (an invalid default is the plugin's mistake; the error
// says so). Throws ConfigError naming the problem, or ConfigErrorList naming each one. Returns the block with the
// schema attached (with_schema), as hosts hand it to the plugin.
Params validate(const Params& block, const ParamSpec* specs, std::size_t count);

}  // namespace mint::sdk
