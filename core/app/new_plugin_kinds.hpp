#pragma once
// The skeletons `mint new-plugin` writes for the filter, estimator, compensator, robot and world kinds
// (sensor and module are in cmd_new_plugin.cpp). Each passes its kind's contract test as written.
#include <string_view>

namespace mint::app {

struct PluginTemplate {
  const char* source;  // NAME.cpp
  const char* test;    // test/NAME_contract_test.cpp
  const char* readme;  // README.md
};

// nullptr for a kind without a template here.
const PluginTemplate* kind_template(std::string_view kind);

}  // namespace mint::app
