# Tests of plugins/estimators: the three estimator plugins (vectorial, tangent, plane_fit) on closed forms, through the plugin files.
mint_add_test(mint_estimator_tests SOURCES estimator_test.cpp LIBRARIES mint_test_support)
target_include_directories(mint_estimator_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_estimator_tests ${mint_math_plugins})
