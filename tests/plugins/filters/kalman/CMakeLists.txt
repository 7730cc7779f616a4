# Tests of plugins/filters/kalman: the kalman filter plugin, through the plugin files.
mint_add_test(mint_kalman_tests SOURCES kalman_test.cpp LIBRARIES mint_test_support)
target_include_directories(mint_kalman_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_kalman_tests ${mint_math_plugins})
