# Tests of plugins/worlds/sim_plane: its library mint_sim_world (pattern files, plane motion, the
# beam cast) and the plugin through its interface with sim_kuka (service, beams, pattern and its
# end, clocks, truth in a report frame, channels, parameters, the world contract kit).
mint_add_test(mint_sim_world_tests
  SOURCES plane_pattern_test.cpp plane_motion_test.cpp beam_cast_test.cpp
  LIBRARIES mint_sim_world)

mint_add_test(mint_sim_plane_tests SOURCES sim_plane_test.cpp LIBRARIES mint_test_support mint_alloc_counter)
target_include_directories(mint_sim_plane_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_sim_plane_tests mint_world_sim_plane mint_robot_sim_kuka)
