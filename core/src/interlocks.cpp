#include <mint/core/interlocks.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mint::core {

namespace {

constexpr const char* kGrammar =
    "expected '<channel> <op> <number>' (op one of == != < <= > >=; terms joined by 'and')";

[[noreturn]] void syntax(std::string_view text, std::size_t at, const std::string& what) {
  throw std::invalid_argument("condition '" + std::string(text) + "': " + what + " at character " +
                              std::to_string(at + 1) + "; " + kGrammar);
}

bool channel_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-' || c == '/';
}

// A cursor over the condition's text.
struct Scanner {
  std::string_view text;
  std::size_t i = 0;
  void skip_spaces() {
    while (i < text.size() && text[i] == ' ') ++i;
  }
  bool done() {
    skip_spaces();
    return i >= text.size();
  }
  std::string_view word() {
    skip_spaces();
    const std::size_t start = i;
    while (i < text.size() && channel_char(text[i])) ++i;
    return text.substr(start, i - start);
  }
  CompareOp op() {
    skip_spaces();
    const std::string_view rest = text.substr(i);
    static constexpr struct {
      const char* spelling;
      CompareOp op;
    } kOps[] = {{"==", CompareOp::eq}, {"!=", CompareOp::ne}, {"<=", CompareOp::le},
                {">=", CompareOp::ge}, {"<", CompareOp::lt},  {">", CompareOp::gt}};
    for (const auto& o : kOps)
      if (rest.starts_with(o.spelling)) {
        i += std::string_view(o.spelling).size();
        return o.op;
      }
    syntax(text, i, rest.empty() ? "no comparison" : "'" + std::string(rest.substr(0, 1)) + "' is no comparison");
  }
  double number() {
    skip_spaces();
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ') ++i;
    const std::string_view n = text.substr(start, i - start);
    double v = 0;
    const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
    if (n.empty() || ec != std::errc() || end != n.data() + n.size() || !std::isfinite(v))
      syntax(text, start, n.empty() ? "no number" : "'" + std::string(n) + "' is not a number");
    return v;
  }
};

bool holds(CompareOp op, double v, double ref) noexcept {
  if (std::isnan(v)) return true;  // no value this tick: hold (safe side)
  switch (op) {
    case CompareOp::eq: return v == ref;
    case CompareOp::ne: return v != ref;
    case CompareOp::lt: return v < ref;
    case CompareOp::le: return v <= ref;
    case CompareOp::gt: return v > ref;
    case CompareOp::ge: return v >= ref;
  }
  return true;
}

}  // namespace

std::vector<InterlockTerm> parse_interlock_condition(std::string_view text) {
  std::vector<InterlockTerm> terms;
  Scanner s{text};
  if (s.done()) syntax(text, 0, "empty condition");
  for (;;) {
    InterlockTerm t;
    s.skip_spaces();
    t.at = s.i;
    const std::string_view name = s.word();
    if (name.empty()) syntax(text, t.at, "no channel name");
    t.channel = std::string(name);
    t.op = s.op();
    t.value = s.number();
    terms.push_back(std::move(t));
    if (s.done()) return terms;
    const std::size_t at = s.i;
    if (s.word() != "and") syntax(text, at, "'" + std::string(text.substr(at)) + "' follows a complete term");
  }
}

std::vector<InterlockEntry> read_interlocks(const sdk::Params& list, const std::vector<PluginEntry>& modules) {
  if (!list.is_list()) list.fail("", "expected a list of { when: \"<channel> <op> <number>\", hold: [module, ...] }");
  sdk::ConfigErrorCollector errors;
  std::vector<InterlockEntry> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    errors.collect([&] {
      const sdk::Params e = list.at(k);
      if (!e.is_map()) e.fail("", "expected { when: \"<channel> <op> <number>\", hold: [module, ...] }");
      e.reject_unknown_keys({"when", "hold"});
      InterlockEntry entry;
      entry.entry = e;
      entry.when = e.string("when");
      try {
        (void)parse_interlock_condition(entry.when);
      } catch (const std::invalid_argument& bad) {
        e.fail("when", bad.what());
      }
      const sdk::Params hold = e.child("hold");
      if (!hold.is_list() || hold.size() == 0) e.fail("hold", "expected a list of the modules to hold, e.g. [perp]");
      for (std::size_t i = 0; i < hold.size(); ++i) {
        const std::string name = hold.at(i).as_string();
        bool known = false;
        for (const auto& m : modules) known = known || m.instance == name;
        if (!known) {
          std::string names;
          for (const auto& m : modules) names += (names.empty() ? "" : ", ") + m.instance;
          hold.at(i).fail("", "no module '" + name + "' to hold (modules: " + (names.empty() ? "none" : names) + ")");
        }
        entry.hold.push_back(name);
      }
      out.push_back(std::move(entry));
    });
  }
  errors.throw_if_any();
  return out;
}

Interlocks::Interlocks(const std::vector<InterlockEntry>& entries, const sdk::Channels& channels,
                       const std::vector<std::string>& module_names) {
  sdk::ConfigErrorCollector errors;
  for (const InterlockEntry& e : entries) {
    errors.collect([&] {
      Rule r;
      r.when = e.when;
      r.hold = e.hold;
      for (const InterlockTerm& t : parse_interlock_condition(e.when)) {
        const sdk::ChannelId id = channels.find(t.channel);
        if (id == sdk::kNoChannel)
          e.entry.fail("when", "condition '" + e.when + "': no channel '" + t.channel + "' at character " +
                                   std::to_string(t.at + 1) +
                                   " (an interlock reads the plugins' channels, as run.csv names them; the core's "
                                   "own core.* are written after it)");
        r.terms.push_back({id, t.op, t.value});
      }
      for (const std::string& name : e.hold)
        for (std::size_t i = 0; i < module_names.size(); ++i)
          if (module_names[i] == name) r.modules.push_back(i);
      rules_.push_back(std::move(r));
    });
  }
  errors.throw_if_any();
}

void Interlocks::evaluate(const sdk::Channels& channels, std::span<char> held) noexcept {
  for (char& h : held) h = 0;
  for (Rule& r : rules_) {
    bool active = true;
    for (const Rule::Term& t : r.terms) active = active && holds(t.op, channels.get(t.channel), t.value);
    r.changed = active != r.active;
    r.active = active;
    if (!active) continue;
    ++r.active_ticks;
    for (std::size_t i : r.modules)
      if (i < held.size()) held[i] = 1;
  }
}

}  // namespace mint::core
