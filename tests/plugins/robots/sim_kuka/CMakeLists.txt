# Tests of plugins/robots/sim_kuka: the simulated robot (plugin and contract kit) and its geometry
# (increment clipping, servo approach). Its world is the world plugin's: tests/plugins/worlds/sim_plane.
mint_add_test(mint_sim_kuka_tests SOURCES sim_kuka_test.cpp sim_geometry_test.cpp
              LIBRARIES mint_test_support mint_alloc_counter)
target_include_directories(mint_sim_kuka_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include
                           ${PROJECT_SOURCE_DIR}/plugins/robots/sim_kuka)
add_dependencies(mint_sim_kuka_tests mint_robot_sim_kuka)
