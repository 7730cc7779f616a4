// Channels have owners (sdk/include/mint/sdk/channels.hpp): only the OwnedChannel that add()
// gave writes; a ChannelId from find() reads; while a plugin is created it adds only
// "<instance>.<signal>" names; the host's ChannelHost writes any channel (test inputs).
#include <mint/sdk/channel_host.hpp>
#include <mint/sdk/channels.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

using namespace mint;

// The compile-time refusal: no set() takes a ChannelId, and no OwnedChannel is made from one.
template <class Handle>
concept Writes = requires(sdk::Channels& c, Handle h) {
  c.set(h, 1.0);
};
static_assert(!Writes<sdk::ChannelId>, "a ChannelId (another plugin's channel, from find()) must not be writable");
static_assert(Writes<sdk::OwnedChannel>);
static_assert(!std::is_constructible_v<sdk::OwnedChannel, sdk::ChannelId>);
static_assert(!std::is_convertible_v<sdk::ChannelId, sdk::OwnedChannel>);
static_assert(std::is_convertible_v<sdk::OwnedChannel, sdk::ChannelId>, "an owned channel reads as any");

namespace {
std::string add_error(sdk::Channels& c, const std::string& name) {
  try {
    c.add(name);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Channels, TheOwnedHandleWritesAndAnyIdReads) {
  sdk::Channels c;
  const sdk::OwnedChannel square = c.add("perp.square");
  const sdk::ChannelId read = c.find("perp.square");
  EXPECT_EQ(read, square.id());
  EXPECT_TRUE(std::isnan(c.get(read)));
  c.set(square, 1.0);
  EXPECT_EQ(c.get(read), 1.0);
  c.set(sdk::OwnedChannel{}, 5.0);  // a handle made by default writes nothing
  EXPECT_EQ(c.get(read), 1.0);
  EXPECT_EQ(c.size(), 1u);
}

TEST(Channels, APluginBeingCreatedAddsOnlyItsOwnNames) {
  sdk::Channels c;
  c.add("perp.square");  // the host (no scope) adds what it likes
  {
    const sdk::ChannelHost::Scope rogue(c, "rogue");
    EXPECT_EQ(add_error(c, "perp.square"),
              "channel 'perp.square' is not rogue's to add: a plugin adds only channels named 'rogue.<signal>' "
              "(another plugin's channels are read, never written)");
    EXPECT_EQ(add_error(c, "perp.stolen"),
              "channel 'perp.stolen' is not rogue's to add: a plugin adds only channels named 'rogue.<signal>' "
              "(another plugin's channels are read, never written)");
    EXPECT_NE(add_error(c, "rogue"), "") << "the bare instance name is no channel";
    EXPECT_NE(add_error(c, "roguex.a"), "") << "a longer instance that starts alike is another plugin";
    EXPECT_EQ(add_error(c, "rogue.acted"), "");
    {
      const sdk::ChannelHost::Scope sensor(c, "rogue.S1");  // a sub-plugin, created by rogue
      EXPECT_EQ(add_error(c, "rogue.S1.raw_mm"), "");
      EXPECT_NE(add_error(c, "rogue.other"), "") << "the sensor's scope is its own instance";
    }
    EXPECT_EQ(add_error(c, "rogue.after_sensor"), "") << "the parent's scope is back";
  }
  EXPECT_EQ(add_error(c, "core.cycle_us"), "") << "outside any creation: the host";
  EXPECT_TRUE(std::isnan(c.get(c.find("perp.square")))) << "no refused add touched it";
}

TEST(Channels, TheHostSetsAnyChannel) {
  sdk::Channels c;
  c.add("perp.square");
  sdk::ChannelHost::set(c, c.find("perp.square"), 1.0);  // `mint plugin-check --channel perp.square=1`
  EXPECT_EQ(c.get(c.find("perp.square")), 1.0);
  sdk::ChannelHost::set(c, sdk::kNoChannel, 2.0);  // out of range: nothing
  EXPECT_EQ(c.size(), 1u);
}
