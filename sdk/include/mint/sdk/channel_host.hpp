#pragma once
// The host's side of the channel table: the core, the contract kits and test hosts. Not for
// plugins (docs/writing-a-plugin.md, "Channels"): a plugin writes only what it added.
#include <mint/sdk/channels.hpp>

#include <string>
#include <string_view>

namespace mint::sdk {

struct ChannelHost {
  // Writes any channel: the inputs a test host scripts for a module (`mint plugin-check
  // --channel perp.square=1`, the module kit's inputs).
  static void set(Channels& channels, ChannelId id, double value) noexcept { channels.set(OwnedChannel(id), value); }

  // While it lives, add() accepts only names "<owner>.<signal>": the host opens one around each
  // plugin's creation (a sub-plugin's nests inside its parent's and gives it back).
  class Scope {
   public:
    Scope(Channels& channels, std::string_view owner) : channels_(channels), previous_(channels.owner_) {
      channels_.owner_ = std::string(owner);
    }
    ~Scope() { channels_.owner_ = std::move(previous_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Channels& channels_;
    std::string previous_;
  };
};

}  // namespace mint::sdk
