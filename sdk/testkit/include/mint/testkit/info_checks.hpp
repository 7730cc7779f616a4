#pragma once
// Checks of a plugin's info record and parameter schema, as plain functions (no GoogleTest):
// the part of the contract that needs no object.
#include <mint/sdk/plugin.hpp>
#include <mint/testkit/check.hpp>

#include <cctype>
#include <cstring>
#include <set>
#include <string>

namespace mint::testkit {

// "1.2.3" or "1.2.3-rc.1" / "1.2.3+build"
inline bool is_semver(const char* v) {
  if (!v) return false;
  int parts = 0;
  const char* p = v;
  while (true) {
    if (!std::isdigit(static_cast<unsigned char>(*p))) return false;
    while (std::isdigit(static_cast<unsigned char>(*p))) ++p;
    ++parts;
    if (parts == 3) return *p == '\0' || *p == '-' || *p == '+';
    if (*p != '.') return false;
    ++p;
  }
}

inline CheckReport info_checks(const sdk::PluginInfo& info) {
  CheckReport report;
  {
    Check c(report, "info record: name, SemVer version, summary, SDK version");
    c.expect(info.name && *info.name, "no name");
    c.expect(is_semver(info.version),
             str("version '", info.version ? info.version : "(null)", "' is not SemVer (x.y.z)"));
    c.expect(info.summary && *info.summary, "no summary");
    c.expect(is_semver(info.sdk_version), "sdk_version is not SemVer");
    if (c.ok())
      c.note(str(info.name, " ", info.version, ", built against SDK ", info.sdk_version, ", ABI ", info.abi_version));
  }
  {
    Check c(report, "parameter schema: keys unique and named, each with help, ranges ordered, defaults valid");
    std::set<std::string> keys;
    if (info.param_count > 0 && !info.params) c.expect(false, str("param_count ", info.param_count, " but no table"));
    for (std::size_t i = 0; info.params && i < info.param_count; ++i) {
      const sdk::ParamSpec& s = info.params[i];
      if (!c.expect(s.key && *s.key, str("entry ", i, " has no key"))) continue;
      c.expect(keys.insert(s.key).second, str("key '", s.key, "' declared twice"));
      c.expect(s.help && *s.help, str("key '", s.key, "' has no help text"));
      c.expect(s.unit != nullptr, str("key '", s.key, "': unit is null (use \"\" for none)"));
      c.expect(s.min <= s.max, str("key '", s.key, "': min ", s.min, " > max ", s.max));
      const std::string problem = sdk::default_problem(s);
      c.expect(problem.empty(), str("key '", s.key, "': ", problem));
    }
    if (c.ok()) c.note(str(info.param_count, " parameters declared"));
  }
  return report;
}

}  // namespace mint::testkit
