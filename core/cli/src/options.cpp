#include <mint/cli/options.hpp>

#include <charconv>
#include <cmath>

namespace mint::cli {

void add_config_options(CLI::App& cmd, ConfigOptions& o) {
  cmd.add_option("config", o.config, "configuration file (YAML)")->required()->check(CLI::ExistingFile);
  cmd.add_option("--set", o.sets, "override a configuration value: key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  cmd.add_option("--plugin-path", o.plugin_dirs, "extra plugin directory (repeatable)")->type_name("DIR");
}

double parse_duration_s(const std::string& text) {
  double value = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, value);
  if (ec != std::errc() || !std::isfinite(value) || value < 0)
    throw CLI::ValidationError("--duration", "'" + text + "' is not a duration (e.g. 10s, 500ms, 2min)");
  const std::string unit(p, e);
  if (unit.empty() || unit == "s") return value;
  if (unit == "ms") return value * 1e-3;
  if (unit == "min" || unit == "m") return value * 60.0;
  if (unit == "h") return value * 3600.0;
  throw CLI::ValidationError("--duration", "unknown unit '" + unit + "' in '" + text + "' (use ms, s, min or h)");
}

CLI::Validator duration_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          parse_duration_s(text);
          return {};
        } catch (const CLI::ValidationError& e) {
          return e.what();
        }
      },
      "DURATION");
}

}  // namespace mint::cli
