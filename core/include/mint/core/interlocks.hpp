#pragma once
// Interlocks between modules (docs/safety.md, "Interlocks"): a top-level `interlocks:` list,
//   interlocks:
//     - { when: "drill.in_material == 1", hold: [perp] }
// While a condition on this tick's channels holds, the named modules' increments are held (the
// identity goes into the command). The core evaluates them between the modules and arbitration,
// records `core.held.<module>`, tells each module in its next CycleContext (`own.held`) and counts
// the ticks in summary.json. A channel without a value this tick (NaN) makes its term true: a
// hold errs toward safety.
#include <mint/core/config.hpp>
#include <mint/sdk/channels.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mint::core {

enum class CompareOp : std::uint8_t { eq, ne, lt, le, gt, ge };

// One term "<channel> <op> <number>".
struct InterlockTerm {
  std::string channel;
  CompareOp op = CompareOp::eq;
  double value = 0;
  std::size_t at = 0;  // where the channel's name starts in the text (0-based), for errors
};

// Parses "<channel> <op> <number>" terms joined by `and`; op one of == != < <= > >=. Throws
// std::invalid_argument whose message says what is wrong and at which character (1-based).
std::vector<InterlockTerm> parse_interlock_condition(std::string_view text);

// The `interlocks:` list, each entry checked (keys, `when:` syntax, `hold:` modules known),
// located. Channels are resolved later, when every plugin has added its own (Interlocks below).
std::vector<InterlockEntry> read_interlocks(const sdk::Params& list, const std::vector<PluginEntry>& modules);

// The interlocks of one run, resolved against the channel table; evaluated every tick without
// allocating.
class Interlocks {
 public:
  // Throws sdk::ConfigError at the entry's `when:` for a channel no plugin added.
  Interlocks(const std::vector<InterlockEntry>& entries, const sdk::Channels& channels,
             const std::vector<std::string>& module_names);

  // Sets held[i] to 1 for every module an active interlock holds (0 otherwise); counts the
  // ticks each interlock was active.
  void evaluate(const sdk::Channels& channels, std::span<char> held) noexcept;

  std::size_t size() const noexcept { return rules_.size(); }
  struct Rule {
    std::string when;
    std::vector<std::string> hold;
    struct Term {
      sdk::ChannelId channel;
      CompareOp op;
      double value;
    };
    std::vector<Term> terms;
    std::vector<std::size_t> modules;  // indices of the held modules
    std::uint64_t active_ticks = 0;
    bool active = false;   // on the last evaluated tick
    bool changed = false;  // it became active or was released on that tick
  };
  const std::vector<Rule>& rules() const noexcept { return rules_; }

 private:
  std::vector<Rule> rules_;
};

}  // namespace mint::core
