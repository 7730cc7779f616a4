#include "test_sensor.hpp"

MINT_TEST_INFO(sizeof(::mint::sdk::PluginInfo) - 8, ::mint::sdk::kAbiVersion, ::mint::sdk::PluginKind::sensor,
               "wrong_size", MINT_SDK_BUILD_ID)
