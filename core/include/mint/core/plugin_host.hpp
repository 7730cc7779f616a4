#pragma once
// Owns what plugins are created with (logger, event queue, services, channels, cycle info) and
// creates plugins by name through the loader. The runtime uses one; so do tools such as
// `mint estimate` that need a few plugins without a cycle.
#include <mint/core/event_queue.hpp>
#include <mint/core/loader.hpp>
#include <mint/sdk/plugin.hpp>

#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace mint::core {

class PluginHost final : public sdk::PluginFactory {
 public:
  PluginHost(PluginLoader& loader, sdk::CycleInfo cycle, std::shared_ptr<spdlog::logger> log);

  // Creates a plugin; a loader problem becomes a ConfigError located at `params`.
  sdk::Owned<sdk::Plugin> create(sdk::PluginKind kind, std::string_view plugin_name, std::string_view instance_name,
                                 const sdk::Params& params) override;
  using sdk::PluginFactory::create;
  // The same, with the instance's seed (CreateContext::seed) drawn from the stream of another
  // name: instance_seed(run seed, seed_stream). The world draws from the robot's stream.
  sdk::Owned<sdk::Plugin> create(sdk::PluginKind kind, std::string_view plugin_name, std::string_view instance_name,
                                 const sdk::Params& params, std::string_view seed_stream);

  sdk::Services& services() { return services_; }
  sdk::Channels& channels() { return channels_; }
  EventQueue& events() { return events_; }
  spdlog::logger& log() { return *log_; }
  const sdk::CycleInfo& cycle() const { return cycle_; }
  // "instance: kind 'plugin' vX" for every plugin created, in order.
  const std::vector<std::string>& created() const { return created_; }
  // A plugin found twice on the search path: "sensor 'NAME': using FILE; also found, not
  // used: FILE2", once a file (also logged as a warning when it is created).
  const std::vector<std::string>& found_twice() const { return found_twice_; }

 private:
  void note_unused_copies(sdk::PluginKind kind, const sdk::PluginInfo& info);

  PluginLoader& loader_;
  sdk::CycleInfo cycle_;
  std::shared_ptr<spdlog::logger> log_;
  EventQueue events_{8192};
  sdk::Services services_;
  sdk::Channels channels_;
  std::deque<sdk::Params> kept_params_;  // CreateContext holds references: keep them stable
  std::deque<std::string> kept_names_;
  std::vector<std::string> created_;
  std::vector<std::string> found_twice_;
};

// The "mint" logger (stderr, colour: stdout stays clean for --json), created once.
std::shared_ptr<spdlog::logger> default_logger();

}  // namespace mint::core
