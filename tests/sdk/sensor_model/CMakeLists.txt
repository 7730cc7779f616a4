# Tests of sdk/sensor_model: the datasheet model and its fault injection.
mint_add_test(mint_sensor_model_tests SOURCES sensor_model_test.cpp fault_injection_test.cpp LIBRARIES mint::sensor_model)
