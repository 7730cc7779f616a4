// libFuzzer entry for the configuration loader (YAML text -> validated RunConfig); also compiled
// into the corpus replay test. Properties checked on every input: no crash, hang or
// out-of-bounds access (sanitizers); every rejection is an sdk::ConfigError (a located message,
// never another exception); every accepted configuration keeps the loader's promises.
#include <mint/core/config.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

namespace {

void check_accepted(const mint::core::RunConfig& c) {
  const bool cycle_ok = c.cycle.period_ns >= 500'000 && c.cycle.period_ns <= 1'000'000'000 &&
                        c.cycle.watchdog_ns >= 1'000'000 && c.cycle.robot_timeout_ns >= 1'000'000;
  const auto& l = c.limits;
  const bool limits_ok = std::isfinite(l.max_step_rotation_rad) && l.max_step_rotation_rad >= 0 &&
                         std::isfinite(l.max_step_translation_mm) && l.max_step_translation_mm >= 0 &&
                         std::isfinite(l.max_total_rotation_rad) && l.max_total_rotation_rad >= 0 &&
                         std::isfinite(l.max_total_translation_mm) && l.max_total_translation_mm >= 0 &&
                         std::isfinite(l.max_step_change_rotation_rad) && l.max_step_change_rotation_rad >= 0 &&
                         std::isfinite(l.max_step_change_translation_mm) && l.max_step_change_translation_mm >= 0;
  if (!cycle_ok || !limits_ok || c.robot.plugin.empty()) __builtin_trap();
  std::set<std::string> names{c.robot.instance};
  for (const auto& m : c.modules) {
    if (m.plugin.empty() || !names.insert(m.instance).second || m.budget_ns < 0) __builtin_trap();
    for (char ch : m.instance)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_accepted(mint::core::parse_config(text, "fuzz.yaml"));
  } catch (const mint::sdk::ConfigError&) {
    // the expected way to refuse
  } catch (...) {
    __builtin_trap();  // anything else escaping the loader is a bug
  }
  return 0;
}
