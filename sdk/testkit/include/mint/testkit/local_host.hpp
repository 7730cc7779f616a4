#pragma once
// Creates plugin objects straight from an info record linked into the test program (compile the
// plugin's source into the test too): no loader, no search path. For out-of-tree plugin tests.
//
//   extern "C" const mint::sdk::PluginInfo* mint_plugin_info();
//   mint::testkit::LocalHost host;
//   auto s = host.make<mint::sdk::DistanceSensor>(*mint_plugin_info(), "{source: {kind: fixed, distance_mm: 80}}");
//
// The parameters are validated against the plugin's schema first, as the mint host does, and
// handed over with the schema attached (absent keys read as its defaults). The
// host cannot create sub-plugins (a module's sensors): create() throws ConfigError.
#include <mint/sdk/plugin.hpp>

#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <deque>
#include <memory>
#include <stdexcept>
#include <string>

namespace mint::testkit {

class LocalHost final : public sdk::PluginFactory {
 public:
  struct CountingEvents final : sdk::EventSink {
    void post(const sdk::Event&) noexcept override { ++count; }
    std::uint64_t count = 0;
  };

  std::shared_ptr<spdlog::logger> logger =
      std::make_shared<spdlog::logger>("local_host", std::make_shared<spdlog::sinks::null_sink_mt>());
  CountingEvents events;
  sdk::Services services;
  sdk::Channels channels;
  sdk::CycleInfo cycle;

  sdk::Owned<sdk::Plugin> create_from(const sdk::PluginInfo& info, const std::string& yaml_params,
                                      const std::string& instance) {
    names_.push_back(instance);
    params_.push_back(sdk::validate(sdk::Params::parse(yaml_params, "<test>"), info.params, info.param_count));
    const sdk::CreateContext ctx{names_.back(), params_.back(), *logger, events,    services,
                                 channels,      *this,          cycle,   cycle.seed};
    char error[1024] = {0};
    sdk::Plugin* p = info.create(ctx, error, sizeof error);
    if (!p) throw std::runtime_error(std::string(info.name) + " failed to create: " + error);
    return sdk::Owned<sdk::Plugin>(p, sdk::PluginDeleter{nullptr, info.destroy});
  }

  template <class T>
  sdk::Owned<T> make(const sdk::PluginInfo& info, const std::string& yaml_params = "{}",
                     const std::string& instance = "under_test") {
    return sdk::owned_cast<T>(create_from(info, yaml_params, instance));
  }

  sdk::Owned<sdk::Plugin> create(sdk::PluginKind, std::string_view plugin_name, std::string_view,
                                 const sdk::Params& params) override {
    throw sdk::ConfigError(params.file(), params.line(), params.column(), params.path(),
                           "the test host cannot create the sub-plugin '" + std::string(plugin_name) + "'");
  }

 private:
  std::deque<sdk::Params> params_;
  std::deque<std::string> names_;
};

}  // namespace mint::testkit
