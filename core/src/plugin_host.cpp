#include <mint/core/plugin_host.hpp>

#include <algorithm>

#include <mint/core/runtime.hpp>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace mint::core {

std::shared_ptr<spdlog::logger> default_logger() {
  auto log = spdlog::get("mint");
  if (!log) log = spdlog::stderr_color_mt("mint");
  return log;
}

PluginHost::PluginHost(PluginLoader& loader, sdk::CycleInfo cycle, std::shared_ptr<spdlog::logger> log)
    : loader_(loader), cycle_(cycle), log_(std::move(log)) {}

sdk::Owned<sdk::Plugin> PluginHost::create(sdk::PluginKind kind, std::string_view plugin_name,
                                           std::string_view instance_name, const sdk::Params& params) {
  return create(kind, plugin_name, instance_name, params, instance_name);
}

sdk::Owned<sdk::Plugin> PluginHost::create(sdk::PluginKind kind, std::string_view plugin_name,
                                           std::string_view instance_name, const sdk::Params& params,
                                           std::string_view seed_stream) {
  const sdk::PluginInfo* info = nullptr;
  try {
    info = &loader_.find(kind, plugin_name);
  } catch (const LoadError& e) {
    // Located at the entry's `plugin:` value (the name that was not found), with the instance.
    const sdk::Params entry = params.enclosing();
    const sdk::Params at = entry.is_map() && entry.has("plugin") ? entry.child("plugin") : params;
    try {
      at.fail("", e.what());
    } catch (const sdk::ConfigError& located) {
      throw sdk::ConfigError(located, with_instance(located.what(), instance_name));
    }
  }
  kept_params_.push_back(params.with_schema(info->params, info->param_count));  // its defaults apply
  kept_names_.emplace_back(instance_name);
  const sdk::CreateContext ctx{kept_names_.back(),
                               kept_params_.back(),
                               *log_,
                               events_,
                               services_,
                               channels_,
                               *this,
                               cycle_,
                               instance_seed(cycle_.seed, seed_stream)};
  sdk::Owned<sdk::Plugin> obj{nullptr, sdk::PluginDeleter{}};
  try {
    obj = loader_.create(*info, ctx);
  } catch (const LoadError& e) {  // already located and attributed: a ConfigError, as the SDK promises
    throw sdk::ConfigError(sdk::ConfigError(params.file(), params.line(), params.column(), params.path(), e.what()),
                           e.what());
  }
  created_.push_back(std::string(instance_name) + ": " + sdk::to_string(kind) + " '" + info->name + "' v" +
                     info->version);
  note_unused_copies(kind, *info);
  return obj;
}

void PluginHost::note_unused_copies(sdk::PluginKind kind, const sdk::PluginInfo& info) {
  const auto copies = loader_.unused_copies(info);
  if (copies.empty()) return;
  std::string line = std::string(sdk::to_string(kind)) + " '" + info.name + "': using " +
                     loader_.file_of(info).string() + "; also found, not used:";
  for (const auto& c : copies) line += " " + c.string();
  if (std::find(found_twice_.begin(), found_twice_.end(), line) != found_twice_.end()) return;
  log_->warn("{}", line);
  found_twice_.push_back(std::move(line));
}

}  // namespace mint::core
