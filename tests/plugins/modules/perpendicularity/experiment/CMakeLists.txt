# Tests of plugins/modules/perpendicularity/experiment: pattern files, JSON, metrics on closed forms, budget,
# outputs of a synthetic run (plots when gnuplot is installed), comparison, progress bar.
file(GLOB experiment_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
mint_add_test(mint_experiment_tests
  SOURCES ${experiment_tests} ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_run.cpp
  LIBRARIES mint_experiment mint::sdk)
target_include_directories(mint_experiment_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
