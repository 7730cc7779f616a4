# Tests of plugins/compensators: the three compensator plugins (unity_saturation, pi, deadbeat), through the plugin files.
mint_add_test(mint_compensator_tests SOURCES compensator_test.cpp LIBRARIES mint_test_support)
target_include_directories(mint_compensator_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_compensator_tests ${mint_math_plugins})
