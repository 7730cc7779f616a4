#pragma once
// Named signals every plugin can publish and read. Channels are added while plugins are created
// (never in the cycle); then the table is frozen and each tick's values are recorded as one row
// of run.csv. Modules also read each other's channels (e.g. "perp.square").
//
// Channels have owners: add() hands the plugin an OwnedChannel, and only an OwnedChannel can be
// written. find() gives a ChannelId, which reads (get) but does not write: a module that tries to
// set another plugin's channel does not compile. While a plugin is created the host lets it add
// only channels named "<its instance>.<signal>", so no plugin can take another's name either.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <mint/sdk/types.hpp>

namespace mint::sdk {

using ChannelId = std::uint32_t;
inline constexpr ChannelId kNoChannel = 0xFFFFFFFFu;

class Channels;
struct ChannelHost;

// A channel its holder added: the only handle that writes. It reads as its ChannelId; one made
// by default writes nothing. No plugin can make one from a ChannelId.
class OwnedChannel {
 public:
  constexpr OwnedChannel() noexcept = default;
  constexpr ChannelId id() const noexcept { return id_; }
  constexpr operator ChannelId() const noexcept { return id_; }  // NOLINT(google-explicit-constructor): reads as any

 private:
  friend class Channels;
  friend struct ChannelHost;
  constexpr explicit OwnedChannel(ChannelId id) noexcept : id_(id) {}
  ChannelId id_ = kNoChannel;
};

class Channels {
 public:
  // Adds a channel; names are unique ("<instance>.<signal>[_unit]"), e.g. "perp.theta_rx_deg".
  // Throws std::logic_error when frozen, when the name exists, or (while a plugin is created)
  // when the name is not "<that plugin's instance>.<signal>".
  OwnedChannel add(std::string_view name);
  ChannelId find(std::string_view name) const noexcept;  // kNoChannel if absent
  void freeze() noexcept { frozen_ = true; }
  bool frozen() const noexcept { return frozen_; }

  // Writes a channel this plugin added. There is no set(ChannelId, ...): another's channel is read only.
  void set(OwnedChannel channel, double value) noexcept {
    if (channel.id_ < values_.size()) values_[channel.id_] = value;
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
  std::vector<NamedCodes> code_names_;
  std::string owner_;  // while a plugin is created: its instance name (ChannelHost::Scope); empty: the host
  friend struct ChannelHost;
};

}  // namespace mint::sdk
