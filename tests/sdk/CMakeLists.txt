# Tests of sdk/: the located parameters, the CSV reader, the step limiter and the in-flight
# history, sdk::make_source (the signal sources), and the SDK as a plugin author gets it
# (installed, with the examples and every new-plugin skeleton built out of tree). The
# transports (sdk/src/transport) are in transport/.
mint_add_test(mint_sdk_tests SOURCES params_test.cpp csv_test.cpp step_limit_test.cpp history_test.cpp
                              run_directory_test.cpp channels_test.cpp LIBRARIES mint::sdk)

# sdk/local_ports.hpp against sockets bound on loopback (mint check's "port taken" note).
mint_add_test(mint_sdk_local_ports_tests SOURCES local_ports_test.cpp LIBRARIES mint::sdk)

mint_add_test(mint_sdk_sources_tests SOURCES sources_test.cpp LIBRARIES mint_test_support mint_alloc_counter)
target_include_directories(mint_sdk_sources_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/testkit/include)
add_dependencies(mint_sdk_sources_tests mint_robot_sim_kuka mint_world_sim_plane mint_sensor_banner_q50 mint_sensor_leuze_odsl8
                 mint_sensor_wenglor_cp08)

# Install this build into a prefix inside the build tree, configure and build sdk/examples against
# the installed package (find_package(mint)), then run the installed `mint` with the example
# plugins and the example package's command. One test: it compiles a small project.
add_test(NAME sdk_install_example
         COMMAND ${CMAKE_COMMAND}
                 -DMINT_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DSANITIZE=${MINT_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_example.cmake)
set_tests_properties(sdk_install_example PROPERTIES TIMEOUT 240 LABELS "sdk;install")

# `mint new-plugin` for every kind: each skeleton, as written, builds out of tree against the
# installed package (-Werror), passes its own contract test and `mint plugin-check`.
add_test(NAME sdk_new_plugin_kinds
         COMMAND ${CMAKE_COMMAND}
                 -DMINT_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/new-plugin-kinds
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DSANITIZE=${MINT_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/new_plugin_kinds.cmake)
set_tests_properties(sdk_new_plugin_kinds PROPERTIES TIMEOUT 600 LABELS "sdk;install")
