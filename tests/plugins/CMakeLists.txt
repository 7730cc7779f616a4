# Tests across the metrology plugin kinds: the SDK's contract kits run on every in-tree estimator,
# filter and compensator, and their benchmark (through the plugin files).
set(mint_math_plugins
  mint_estimator_vectorial mint_estimator_tangent mint_estimator_plane_fit mint_estimator_surface_fit
  mint_filter_kalman
  mint_compensator_unity_saturation mint_compensator_pi mint_compensator_deadbeat)
set(mint_math_plugins ${mint_math_plugins} PARENT_SCOPE)

mint_add_test(mint_math_contract_tests SOURCES math_contract_test.cpp LIBRARIES mint_test_support mint_alloc_counter)
target_include_directories(mint_math_contract_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_math_contract_tests ${mint_math_plugins})

if(MINT_BUILD_BENCHMARKS)
  add_executable(mint_math_bench math_bench.cpp)
  target_link_libraries(mint_math_bench PRIVATE benchmark::benchmark mint_test_support mint_warnings)
  target_include_directories(mint_math_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
  add_dependencies(mint_math_bench ${mint_math_plugins})
endif()
