#include <mint/sdk/channels.hpp>

#include <algorithm>
#include <stdexcept>

namespace mint::sdk {

OwnedChannel Channels::add(std::string_view name) {
  if (frozen_) throw std::logic_error("channel '" + std::string(name) + "' added after the run started");
  if (!owner_.empty() && !(name.size() > owner_.size() && name.starts_with(owner_) && name[owner_.size()] == '.'))
    throw std::logic_error("channel '" + std::string(name) + "' is not " + owner_ + "'s to add: a plugin adds only " +
                           "channels named '" + owner_ + ".<signal>' (another plugin's channels are read, never " +
                           "written)");
  if (find(name) != kNoChannel) throw std::logic_error("channel '" + std::string(name) + "' exists already");
  names_.emplace_back(name);
  values_.push_back(kNaN);
  return OwnedChannel(static_cast<ChannelId>(names_.size() - 1));
}

void Channels::name_codes(ChannelId id, std::vector<CodeName> codes) {
  if (id >= names_.size()) throw std::logic_error("name_codes: no channel " + std::to_string(id));
  for (auto& n : code_names_)
    if (n.channel == id) {
      n.codes = std::move(codes);
      return;
    }
  code_names_.push_back({id, std::move(codes)});
}

ChannelId Channels::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<ChannelId>(i);
  return kNoChannel;
}

void Channels::clear_values() noexcept { std::fill(values_.begin(), values_.end(), kNaN); }

}  // namespace mint::sdk
