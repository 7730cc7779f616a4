// Params: yaml-cpp behind a located, typed view. Every error carries file:line:column and the
// key path so that users can find the mistake without reading code.
#include <mint/sdk/params.hpp>

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mint::sdk {

namespace detail {
struct ParamsNode {
  YAML::Node node;
  std::string file;
  std::string path;
  int line = 0;                      // 1-based; 0 unknown
  int column = 0;                    // 1-based; 0 unknown
  const ParamSpec* specs = nullptr;  // the schema attached by with_schema(), if any
  std::size_t spec_count = 0;
  // Key paths set on the command line, with their text (with_overrides()); shared by children.
  std::shared_ptr<const std::vector<std::pair<std::string, std::string>>> overrides = nullptr;
  std::shared_ptr<const ParamsNode> parent = nullptr;  // the map this node is a value of
};
}  // namespace detail

namespace {

std::string format_error(const std::string& file, int line, int column, const std::string& path,
                         const std::string& what) {
  std::string out = file.empty() ? std::string("<config>") : file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  out += ": ";
  if (!path.empty()) out += path + ": ";
  out += what;
  return out;
}

std::string join_path(const std::string& parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  return parent + "." + std::string(key);
}

void mark_of(const YAML::Node& n, int& line, int& column) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) {
    line = column = 0;
  } else {
    line = m.line + 1;
    column = m.column + 1;
  }
}

const char* kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "unknown";
}

// Parses a YAML scalar as a finite double, locale-independently.
bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* b = text.data();
  const char* e = b + text.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  if (ec != std::errc() || p != e) return false;
  return std::isfinite(out);
}

bool parse_integer(const std::string& text, std::int64_t& out) {
  if (text.empty()) return false;
  const char* b = text.data();
  const char* e = b + text.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && p == e;
}

bool parse_bool(const std::string& t, bool& out) {
  if (t == "true" || t == "True" || t == "TRUE") {
    out = true;
    return true;
  }
  if (t == "false" || t == "False" || t == "FALSE") {
    out = false;
    return true;
  }
  return false;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key_path, std::string what)
    : std::runtime_error(format_error(file, line, column, key_path, what)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      problem_(std::move(what)),
      line_(line),
      column_(column) {}

ConfigError::ConfigError(const ConfigError& first, const std::string& text)
    : std::runtime_error(text),
      file_(first.file_),
      key_path_(first.key_path_),
      problem_(first.problem_),
      line_(first.line_),
      column_(first.column_) {}

namespace {
std::string joined_lines(const std::vector<ConfigError>& errors) {
  if (errors.empty()) throw std::logic_error("ConfigErrorList needs at least one error");
  std::string text;
  for (const auto& e : errors) text += (text.empty() ? "" : "\n") + std::string(e.what());
  return text;
}
}  // namespace

ConfigErrorList::ConfigErrorList(std::vector<ConfigError> errors)
    : ConfigError(errors.empty() ? ConfigError("", 0, 0, "", "") : errors.front(), joined_lines(errors)),
      errors_(std::move(errors)) {}

void ConfigErrorCollector::throw_if_any() const {
  if (errors_.empty()) return;
  if (errors_.size() == 1) throw errors_.front();
  throw ConfigErrorList(errors_);
}

namespace {
// A ConfigError at `path`; a path at or below a `--set` override names the override instead of
// the file (its value has no place in the file: yaml-cpp marks it 1:1).
// "--set key=value" as the place of an error; quoted as a shell would ('--set key={a: 1}') when
// the value holds ": ", so that the place ends at the first ": " after it.
[[noreturn]] void throw_at(const detail::ParamsNode& n, int line, int col, const std::string& path,
                           const std::string& problem) {
  if (n.overrides) {
    for (const auto& [o, value] : *n.overrides) {
      const bool below = path.size() > o.size() && path.compare(0, o.size(), o) == 0 &&
                         (path[o.size()] == '.' || path[o.size()] == '[');
      if (path == o || below) throw ConfigError(override_place(o, value), 0, 0, below ? path : "", problem);
    }
  }
  throw ConfigError(n.file, line, col, path, problem);
}
}  // namespace

Params Params::with_overrides(std::vector<std::pair<std::string, std::string>> path_value) const {
  auto n = std::make_shared<detail::ParamsNode>(*node_);
  n->overrides = std::make_shared<const std::vector<std::pair<std::string, std::string>>>(std::move(path_value));
  return Params(std::move(n));
}

Params::Params()
    : Params(std::make_shared<detail::ParamsNode>(
          detail::ParamsNode{YAML::Node(YAML::NodeType::Map), "", "", 0, 0, nullptr, 0})) {}

Params::Params(std::shared_ptr<const detail::ParamsNode> n) : node_(std::move(n)) {}

Params Params::parse(std::string_view yaml_text, std::string file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int col = e.mark.is_null() ? 0 : e.mark.column + 1;
    throw ConfigError(file_name, line, col, "", "invalid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  auto n = std::make_shared<detail::ParamsNode>();
  n->node = root;
  n->file = std::move(file_name);
  mark_of(root, n->line, n->column);
  return Params(std::move(n));
}

Params Params::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, 0, "", "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

Params Params::wrap(const void* yaml_node, std::string file, std::string path) {
  auto n = std::make_shared<detail::ParamsNode>();
  n->node = *static_cast<const YAML::Node*>(yaml_node);
  n->file = std::move(file);
  n->path = std::move(path);
  mark_of(n->node, n->line, n->column);
  return Params(std::move(n));
}

const void* Params::native() const { return &node_->node; }

bool Params::is_map() const { return node_->node.IsMap(); }
bool Params::is_list() const { return node_->node.IsSequence(); }
bool Params::is_scalar() const { return node_->node.IsScalar(); }
bool Params::is_null() const { return !node_->node.IsDefined() || node_->node.IsNull(); }
std::size_t Params::size() const { return (node_->node.IsMap() || node_->node.IsSequence()) ? node_->node.size() : 0; }

bool Params::has(std::string_view key) const {
  if (!node_->node.IsMap()) return false;
  for (const auto& kv : node_->node)
    if (kv.first.Scalar() == key) return true;
  return false;
}

std::vector<std::string> Params::keys() const {
  std::vector<std::string> out;
  if (!node_->node.IsMap()) return out;
  for (const auto& kv : node_->node) out.push_back(kv.first.Scalar());
  return out;
}

std::string Params::where() const {
  std::string out = node_->file.empty() ? std::string("<config>") : node_->file;
  if (node_->line > 0) out += ":" + std::to_string(node_->line) + ":" + std::to_string(node_->column);
  return out;
}
const std::string& Params::path() const { return node_->path; }
const std::string& Params::file() const { return node_->file; }
int Params::line() const { return node_->line; }
int Params::column() const { return node_->column; }

void Params::fail(std::string_view key, const std::string& problem) const {
  if (!key.empty() && node_->node.IsMap()) {
    for (const auto& kv : node_->node) {
      if (kv.first.Scalar() == key) {
        int line = 0, col = 0;
        mark_of(kv.second, line, col);
        throw_at(*node_, line, col, join_path(node_->path, key), problem);
      }
    }
  }
  throw_at(*node_, node_->line, node_->column, key.empty() ? node_->path : join_path(node_->path, key), problem);
}

Params Params::child(std::string_view key) const {
  if (node_->node.IsMap()) {
    for (const auto& kv : node_->node) {
      if (kv.first.Scalar() == key) {
        Params c = wrap(&kv.second, node_->file, join_path(node_->path, key));
        const_cast<detail::ParamsNode&>(*c.node_).overrides = node_->overrides;
        const_cast<detail::ParamsNode&>(*c.node_).parent = node_;
        return c;
      }
    }
  }
  if (const ParamSpec* s = spec(key); s && s->default_value) {
    // The schema's default, located at the block that omits it.
    auto n = std::make_shared<detail::ParamsNode>();
    n->node = YAML::Load(s->default_value);  // checked by validate() / default_problem()
    n->file = node_->file;
    n->path = join_path(node_->path, key);
    n->line = node_->line;
    n->column = node_->column;
    n->overrides = node_->overrides;
    n->parent = node_;
    return Params(std::move(n));
  }
  if (!node_->node.IsMap()) fail("", std::string("expected a map, got ") + kind_name(node_->node));
  fail(key, "missing required key");
}

Params Params::with_schema(const ParamSpec* specs, std::size_t count) const {
  auto n = std::make_shared<detail::ParamsNode>(*node_);
  n->specs = specs;
  n->spec_count = specs ? count : 0;
  return Params(std::move(n));
}

const ParamSpec* Params::spec(std::string_view key) const {
  for (std::size_t i = 0; i < node_->spec_count; ++i)
    if (node_->specs[i].key && key == node_->specs[i].key) return &node_->specs[i];
  return nullptr;
}

bool Params::is_default(std::string_view key) const {
  const ParamSpec* s = spec(key);
  return s && s->default_value && !has(key);
}

Params Params::child_or_empty(std::string_view key) const {
  if (has(key)) return child(key);
  auto n = std::make_shared<detail::ParamsNode>();
  n->node = YAML::Node(YAML::NodeType::Map);
  n->file = node_->file;
  n->path = join_path(node_->path, key);
  n->line = node_->line;
  n->column = node_->column;
  n->overrides = node_->overrides;
  n->parent = node_;
  return Params(std::move(n));
}

Params Params::enclosing() const { return node_->parent ? Params(node_->parent) : *this; }

Params Params::at(std::size_t index) const {
  if (!node_->node.IsSequence()) fail("", std::string("expected a list, got ") + kind_name(node_->node));
  if (index >= node_->node.size()) fail("", "index " + std::to_string(index) + " out of range");
  const YAML::Node e = node_->node[index];
  Params c = wrap(&e, node_->file, node_->path + "[" + std::to_string(index) + "]");
  const_cast<detail::ParamsNode&>(*c.node_).overrides = node_->overrides;
  return c;
}

std::vector<Params> Params::list(std::string_view key) const {
  const Params c = child(key);
  if (!c.is_list()) c.fail("", std::string("expected a list, got ") + kind_name(c.node_->node));
  std::vector<Params> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(c.at(i));
  return out;
}

double Params::as_number() const {
  double v = 0;
  if (!node_->node.IsScalar() || !parse_number(node_->node.Scalar(), v))
    fail("", "expected a finite number, got " +
                 (node_->node.IsScalar() ? "'" + node_->node.Scalar() + "'" : std::string(kind_name(node_->node))));
  return v;
}

std::string Params::as_string() const {
  if (!node_->node.IsScalar()) fail("", std::string("expected a string, got ") + kind_name(node_->node));
  return node_->node.Scalar();
}

double Params::number(std::string_view key) const { return child(key).as_number(); }

double Params::number_in(std::string_view key, double min, double max) const {
  const double v = number(key);
  if (v < min || v > max) {
    std::ostringstream os;
    os << "value " << v << " out of range [" << min << ", " << max << "]";
    fail(key, os.str());
  }
  return v;
}

std::size_t Params::choice(std::string_view key, std::initializer_list<std::string_view> options) const {
  const std::string v = string(key);
  std::size_t i = 0;
  for (auto o : options) {
    if (o == v) return i;
    ++i;
  }
  std::string list;
  i = 0;
  for (auto o : options) {
    list += (i == 0 ? "" : (i + 1 == options.size() ? " or " : ", ")) + std::string(o);
    ++i;
  }
  child(key).fail("", "expected " + list + ", got '" + v + "'");
}

std::int64_t Params::integer(std::string_view key) const {
  const Params c = child(key);
  std::int64_t v = 0;
  if (!c.is_scalar() || !parse_integer(c.node_->node.Scalar(), v))
    c.fail("", "expected an integer, got " +
                   (c.is_scalar() ? "'" + c.node_->node.Scalar() + "'" : std::string(kind_name(c.node_->node))));
  return v;
}

bool Params::boolean(std::string_view key) const {
  const Params c = child(key);
  bool v = false;
  if (!c.is_scalar() || !parse_bool(c.node_->node.Scalar(), v))
    c.fail("", "expected true or false, got " +
                   (c.is_scalar() ? "'" + c.node_->node.Scalar() + "'" : std::string(kind_name(c.node_->node))));
  return v;
}

std::string Params::string(std::string_view key) const { return child(key).as_string(); }

std::vector<double> Params::numbers(std::string_view key) const {
  const Params c = child(key);
  if (!c.is_list()) c.fail("", std::string("expected a list of numbers, got ") + kind_name(c.node_->node));
  std::vector<double> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(c.at(i).as_number());
  return out;
}

namespace {
// A fallback in the code for a key whose schema has a default: two defaults, the bug ParamSpec's
// default_value exists to prevent.
void refuse_second_default(const Params& p, std::string_view key, const char* accessor) {
  const ParamSpec* s = p.spec(key);
  if (s && s->default_value)
    p.fail(key, std::string("the plugin reads this key with ") + accessor +
                    "(key, fallback) but its schema gives the default '" + s->default_value +
                    "': a plugin bug, it should read the key without a fallback");
}
}  // namespace

double Params::number_or(std::string_view key, double fallback) const {
  refuse_second_default(*this, key, "number_or");
  return has(key) ? number(key) : fallback;
}
std::int64_t Params::integer_or(std::string_view key, std::int64_t fallback) const {
  refuse_second_default(*this, key, "integer_or");
  return has(key) ? integer(key) : fallback;
}
bool Params::boolean_or(std::string_view key, bool fallback) const {
  refuse_second_default(*this, key, "boolean_or");
  return has(key) ? boolean(key) : fallback;
}
std::string Params::string_or(std::string_view key, std::string fallback) const {
  refuse_second_default(*this, key, "string_or");
  return has(key) ? string(key) : std::move(fallback);
}

void Params::reject_unknown_keys(const std::vector<std::string_view>& allowed) const {
  if (!node_->node.IsMap()) return;
  ConfigErrorCollector errors;
  for (const auto& kv : node_->node) {
    const std::string& k = kv.first.Scalar();
    bool ok = false;
    for (auto a : allowed) ok = ok || (a == k);
    if (!ok) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      int line = 0, col = 0;
      mark_of(kv.first, line, col);
      errors.collect([&] {
        throw_at(*node_, line, col, join_path(node_->path, k),
                 "unknown key (allowed here: " + (list.empty() ? std::string("none") : list) + ")");
      });
    }
  }
  errors.throw_if_any();
}

std::string Params::file_path(std::string_view key) const {
  std::string value = string(key);  // not const: returned by move
  const std::filesystem::path p(value);
  if (p.is_absolute() || node_->file.empty() || node_->file.front() == '<') return value;
  return (std::filesystem::path(node_->file).parent_path() / p).lexically_normal().string();
}

std::string Params::to_yaml() const {
  YAML::Emitter e;
  e << node_->node;
  return e.c_str();
}

const char* to_string(ParamType t) noexcept {
  switch (t) {
    case ParamType::number: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::string: return "string";
    case ParamType::number_list: return "number list";
    case ParamType::map: return "map";
    case ParamType::list: return "list";
    case ParamType::any: return "any";
  }
  return "unknown";
}

namespace {

std::string range_problem(double v, const ParamSpec& s) {
  std::ostringstream os;
  os << "value " << v << " out of range [" << s.min << ", " << s.max << "]";
  return os.str();
}

// Checks the value of s.key in `block` (present, or the schema's default) against its type and
// range. Throws ConfigError located at the value.
void check_value(const Params& block, const ParamSpec& s) {
  const Params c = block.child(s.key);
  switch (s.type) {
    case ParamType::number: {
      const double v = c.as_number();
      if (v < s.min || v > s.max) c.fail("", range_problem(v, s));
      break;
    }
    case ParamType::integer: {
      const auto v = block.integer(s.key);
      if (static_cast<double>(v) < s.min || static_cast<double>(v) > s.max)
        c.fail("", range_problem(static_cast<double>(v), s));
      break;
    }
    case ParamType::boolean: block.boolean(s.key); break;
    case ParamType::string: c.as_string(); break;
    case ParamType::number_list:
      for (double v : block.numbers(s.key))
        if (v < s.min || v > s.max) c.fail("", range_problem(v, s));
      break;
    case ParamType::map:
      if (!c.is_map()) c.fail("", "expected a map");
      break;
    case ParamType::list:
      if (!c.is_list()) c.fail("", "expected a list");
      break;
    case ParamType::any: break;
  }
}

}  // namespace

std::string default_problem(const ParamSpec& s) {
  if (!s.default_value) return "";
  const std::string text = s.default_value;
  if (s.required) return "a required key has a default ('" + text + "'): drop one of them";
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return "default '" + text + "' is not valid YAML: " + e.msg;
  }
  YAML::Node holder(YAML::NodeType::Map);
  holder[s.key ? s.key : ""] = value;
  try {
    check_value(Params::wrap(&holder, "<default>", ""), s);
  } catch (const ConfigError& e) {
    return "default '" + text + "': " + e.problem();
  }
  return "";
}

Params validate(const Params& block, const ParamSpec* specs, std::size_t count) {
  if (!block.is_null() && !block.is_map()) block.fail("", "expected a map of parameters");
  ConfigErrorCollector errors;  // every problem of the block in one pass
  for (std::size_t i = 0; i < count; ++i) {
    const std::string problem = default_problem(specs[i]);
    if (!problem.empty())
      errors.collect(
          [&] { block.fail(specs[i].key, "the plugin's schema is wrong (not this configuration): " + problem); });
  }
  std::vector<std::string_view> allowed;
  allowed.reserve(count);
  for (std::size_t i = 0; i < count; ++i) allowed.emplace_back(specs[i].key);
  errors.collect([&] { block.reject_unknown_keys(allowed); });
  for (std::size_t i = 0; i < count; ++i) {
    const ParamSpec& s = specs[i];
    errors.collect([&] {
      if (block.has(s.key)) {
        check_value(block, s);
      } else if (s.required) {
        std::string msg = std::string("missing required key (") + to_string(s.type);
        if (s.unit && *s.unit) msg += std::string(", ") + s.unit;
        msg += std::string("): ") + (s.help ? s.help : "");
        block.fail(s.key, msg);
      }
    });
  }
  errors.throw_if_any();
  return block.with_schema(specs, count);
}

}  // namespace mint::sdk
