#pragma once
// Named signals every plugin can publish and read. Channels are added while plugins are created
// (never in the cycle); then the table is frozen and each tick's values are recorded as one row
// of run.csv. Modules also read each other's channels (e.g. "perpendicularity.square").
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <mint/sdk/types.hpp>

namespace mint::sdk {

using ChannelId = std::uint32_t;
inline constexpr ChannelId kNoChannel = 0xFFFFFFFFu;

class Channels {
 public:
  // Adds a channel; names are unique ("<instance>.<signal>[_unit]"), e.g. "perp.theta_rx_deg".
  // Throws std::logic_error when frozen or when the name exists.
  ChannelId add(std::string_view name);
  ChannelId find(std::string_view name) const noexcept;  // kNoChannel if absent
  void freeze() noexcept { frozen_ = true; }
  bool frozen() const noexcept { return frozen_; }

  void set(ChannelId id, double value) noexcept {
    if (id < values_.size()) values_[id] = value;
  }
  double get(ChannelId id) const noexcept { return id < values_.size() ? values_[id] : kNaN; }
  std::size_t size() const noexcept { return values_.size(); }
  const std::string& name(ChannelId id) const { return names_.at(id); }
  const std::vector<std::string>& names() const noexcept { return names_; }
  const double* data() const noexcept { return values_.data(); }
  void clear_values() noexcept;  // sets every value to NaN (start of a tick)

  // A channel that carries codes (a fault cause, a state, a 1-based index) gives each code's
  // name, so that summary.json's "channel_codes" says what run.csv's numbers mean:
  //   channels.name_codes(ch_fault, {{0, "none"}, {3, "out_of_range"}});
  // Called while plugins are created; again for the same channel replaces the names.
  struct CodeName {
    int code;
    std::string name;
  };
  void name_codes(ChannelId id, std::vector<CodeName> codes);
  // The named channels with their codes, in the order they were named.
  struct NamedCodes {
    ChannelId channel;
    std::vector<CodeName> codes;
  };
  const std::vector<NamedCodes>& code_names() const noexcept { return code_names_; }

 private:
  std::vector<std::string> names_;
  std::vector<double> values_;
  bool frozen_ = false;
  std::vector<NamedCodes> code_names_;  // last: the members before it keep their place
};

}  // namespace mint::sdk
