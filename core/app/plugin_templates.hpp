#pragma once
// The skeletons `mint new-plugin` writes: the files of sdk/templates (one folder a plugin kind:
// plugin.cpp.in, contract_test.cpp.in, README.md.in; CMakeLists.txt.in shared), built into the
// program at build time so that an installed mint needs no data folder. `@NAME@`-style markers
// are filled in by cmd_new_plugin.cpp.
#include <span>
#include <string_view>

namespace mint::app {

struct TemplateFile {
  std::string_view path;  // relative to sdk/templates, e.g. "sensor/plugin.cpp.in"
  std::string_view text;
};

std::span<const TemplateFile> plugin_templates() noexcept;

}  // namespace mint::app
