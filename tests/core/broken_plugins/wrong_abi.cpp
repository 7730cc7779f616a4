#include "test_sensor.hpp"

MINT_TEST_INFO(sizeof(::mint::sdk::PluginInfo), 999, ::mint::sdk::PluginKind::sensor, "wrong_abi", MINT_SDK_BUILD_ID)
