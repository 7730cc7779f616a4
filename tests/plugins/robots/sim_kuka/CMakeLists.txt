# Tests of plugins/robots/sim_kuka: the simulated robot (plugin and contract kit) and its world
# (pattern files, plane motion, beam geometry).
mint_add_test(mint_sim_world_tests
  SOURCES plane_pattern_test.cpp plane_motion_test.cpp sim_geometry_test.cpp
  LIBRARIES mint_sim_world)

mint_add_test(mint_sim_kuka_tests SOURCES sim_kuka_test.cpp LIBRARIES mint_test_support mint_alloc_counter)
target_include_directories(mint_sim_kuka_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_sim_kuka_tests mint_robot_sim_kuka)
