# Tests of plugins/sensors: the three sensor plugins against their datasheets and the contract
# kit, and their `calibration:` parameter.
mint_add_test(mint_sim_sensor_tests SOURCES sensor_plugins_test.cpp LIBRARIES mint_test_support mint_alloc_counter)
target_include_directories(mint_sim_sensor_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_sim_sensor_tests mint_robot_sim_kuka mint_world_sim_plane mint_sensor_banner_q50 mint_sensor_leuze_odsl8
                 mint_sensor_wenglor_cp08)

mint_add_test(mint_sensor_calibration_tests SOURCES sensor_calibration_test.cpp LIBRARIES mint_test_support)
add_dependencies(mint_sensor_calibration_tests mint_sensor_wenglor_cp08)
