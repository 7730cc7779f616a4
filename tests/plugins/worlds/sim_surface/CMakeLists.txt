# Tests of plugins/worlds/sim_surface: the analytic surfaces and the CAD mesh against closed forms,
# the shipped example mesh against its generator, and the plugin through its interface (the
# truth at the drilling point, the world contract with its finite-difference normal check,
# located errors).
mint_add_test(mint_sim_surface_tests SOURCES sim_surface_test.cpp
              LIBRARIES mint_sim_surface mint_test_support mint_alloc_counter)
target_include_directories(mint_sim_surface_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_sim_surface_tests mint_world_sim_surface)

if(MINT_BUILD_BENCHMARKS)
  add_executable(mint_mesh_cast_bench mesh_cast_bench.cpp)
  target_link_libraries(mint_mesh_cast_bench PRIVATE benchmark::benchmark mint_sim_surface mint_warnings)
  set_target_properties(mint_mesh_cast_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
