# Tests of plugins/estimators: the three estimator plugins (vectorial, tangent, plane_fit) on closed forms, through the plugin files.
mint_add_test(mint_estimator_tests SOURCES estimator_test.cpp LIBRARIES mint_test_support)
target_include_directories(mint_estimator_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_estimator_tests ${mint_math_plugins})

# surface_fit on curved skins against closed forms (the issue's figures), its models directly, and
# the drilling point the SDK gives the plane estimators.
mint_add_test(mint_surface_fit_tests SOURCES surface_fit_test.cpp LIBRARIES mint_test_support mint_surface_fit_math
              mint_alloc_counter)
target_include_directories(mint_surface_fit_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_surface_fit_tests ${mint_math_plugins})

if(MINT_BUILD_BENCHMARKS)
  add_executable(mint_surface_fit_bench surface_fit_bench.cpp)
  target_link_libraries(mint_surface_fit_bench PRIVATE benchmark::benchmark mint_test_support mint_warnings)
  target_include_directories(mint_surface_fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
  add_dependencies(mint_surface_fit_bench ${mint_math_plugins})
endif()
