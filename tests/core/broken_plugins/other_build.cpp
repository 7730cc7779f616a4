#include "test_sensor.hpp"

MINT_TEST_INFO(sizeof(::mint::sdk::PluginInfo), ::mint::sdk::kAbiVersion, ::mint::sdk::PluginKind::sensor,
               "other_build", "gcc-0;cxx11abi-0;eigen-0.0;eigen-align-0;spdlog-0.0")
