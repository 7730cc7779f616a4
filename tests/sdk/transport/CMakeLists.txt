# Tests of sdk/src/transport: sensor transports (source: modbus_tcp, serial): the register codec, the lock-free hand-off,
# the serial framing (a plugin's own binary one too), both sources against a loopback Modbus TCP test server and a
# pseudo-terminal pair, the sensors decoding their wire signal, and a closed loop through Modbus.
# The Modbus TCP test server (mint_modbus_test_server) is the SDK's, in sdk/tools/modbus_test_server.

set(transport_src ${PROJECT_SOURCE_DIR}/sdk/src)  # the transports' pure headers

mint_add_test(mint_transport_unit_tests
  SOURCES register_codec_test.cpp latest_sample_test.cpp serial_framing_test.cpp signal_decode_test.cpp
  LIBRARIES mint::sdk mint::sensor_model Threads::Threads)
target_include_directories(mint_transport_unit_tests PRIVATE ${transport_src})

mint_add_test(mint_sensor_io_tests
  SOURCES modbus_source_test.cpp serial_source_test.cpp binary_framing_test.cpp
  LIBRARIES mint_test_support mint_alloc_counter mint_modbus_test_server mint::sensor_model)
target_include_directories(mint_sensor_io_tests PRIVATE ${transport_src})
add_dependencies(mint_sensor_io_tests mint_sensor_banner_q50 mint_sensor_leuze_odsl8 mint_sensor_wenglor_cp08)
mint_add_test(mint_modbus_closed_loop_tests
  SOURCES modbus_closed_loop_test.cpp
  LIBRARIES mint_core mint_test_support mint_modbus_test_server nlohmann_json::nlohmann_json)
add_dependencies(mint_modbus_closed_loop_tests mint_robot_sim_kuka mint_world_sim_plane mint_module_perpendicularity
                 mint_sensor_leuze_odsl8 mint_sensor_banner_q50 mint_filter_kalman mint_estimator_vectorial
                 mint_estimator_tangent mint_estimator_plane_fit mint_compensator_unity_saturation)
