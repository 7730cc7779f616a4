# Tests of sdk/testkit: the contract kits fail the plugins that break their contract (sensors
# that break their declared datasheet in one way each); the module kit scripts inputs over time.
mint_add_test(mint_testkit_tests SOURCES sensor_kit_test.cpp module_kit_test.cpp
              LIBRARIES mint::testkit mint::sensor_model mint::alloc_counter)
