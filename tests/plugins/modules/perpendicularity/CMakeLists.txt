# Tests of plugins/modules/perpendicularity: the correction law and the sensor-fault detectors
# (the module's own library). The package's experiment/ and calibration/ libraries are tested in
# the folders of the same names; the module in the loop by tests/core (the whole runtime).
mint_add_test(mint_correction_law_tests SOURCES correction_law_test.cpp LIBRARIES mint_perpendicularity_core)
mint_add_test(mint_fault_detector_tests SOURCES fault_detector_test.cpp LIBRARIES mint_perpendicularity_core)
mint_add_test(mint_drill_point_tests SOURCES drill_point_test.cpp LIBRARIES mint_perpendicularity_core mint_test_support)
add_dependencies(mint_drill_point_tests mint_estimator_vectorial mint_estimator_plane_fit)

# The package's commands as a user runs them: `mint experiment`, then `--analyse-only`.
add_test(NAME perpendicularity.experiment_commands
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/experiment_commands
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/experiment_commands.cmake)
set_tests_properties(perpendicularity.experiment_commands PROPERTIES TIMEOUT 120)

# `mint compare`: grids, an interrupted sweep resumed, seeds, effective configurations, replay;
# the plan run by GNU parallel when it is installed (scripts/install-deps.sh).
find_program(MINT_GNU_PARALLEL parallel)
add_test(NAME perpendicularity.compare_commands
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compare_commands
                 "-DPARALLEL=$<$<BOOL:${MINT_GNU_PARALLEL}>:${MINT_GNU_PARALLEL}>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_commands.cmake)
set_tests_properties(perpendicularity.compare_commands PROPERTIES TIMEOUT 300)

# `mint tune`: files written, the best configuration checked, reproducible for a --seed, an
# interrupted search resumed, an objective that cannot be met, wrong input.
add_test(NAME perpendicularity.tune_commands
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tune_commands
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tune_commands.cmake)
set_tests_properties(perpendicularity.tune_commands PROPERTIES TIMEOUT 300)

# The curved-skin commands as a user runs them: estimate, budget --radius, check's warning, errors.
add_test(NAME perpendicularity.curved_commands
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/curved_commands
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/curved_commands.cmake)
set_tests_properties(perpendicularity.curved_commands PROPERTIES TIMEOUT 120)

# A part program run and summed up by `mint holes`, as a user does.
add_test(NAME perpendicularity.holes_commands
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/holes_commands
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/holes_commands.cmake)
set_tests_properties(perpendicularity.holes_commands PROPERTIES TIMEOUT 120)
# --plugin-path on every command of the package: a sensor found only in a test-only directory
# (never installed) and the fault tests' estimator.
set(extra_plugin_dir "${CMAKE_CURRENT_BINARY_DIR}/extra_plugins")
add_library(mint_test_sensor_extra_laser MODULE extra_plugins/extra_laser.cpp)
target_link_libraries(mint_test_sensor_extra_laser PRIVATE mint::sdk mint::sensor_model mint_warnings)
set_target_properties(mint_test_sensor_extra_laser PROPERTIES PREFIX "" OUTPUT_NAME "mint_sensor_extra_laser"
                                                             LIBRARY_OUTPUT_DIRECTORY "${extra_plugin_dir}"
                                                             CXX_VISIBILITY_PRESET hidden)
add_test(NAME perpendicularity.plugin_path_commands
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/plugin_path_commands -DEXTRA=${extra_plugin_dir}
                 -DFAULTY=${MINT_FAULT_PLUGIN_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_path_commands.cmake)
set_tests_properties(perpendicularity.plugin_path_commands PROPERTIES TIMEOUT 300)

# One range check: each sensor plugin's status and the module's fault detector at the range ends.
mint_add_test(mint_range_agreement_tests SOURCES range_agreement_test.cpp
              LIBRARIES mint_perpendicularity_core mint_test_support)
add_dependencies(mint_range_agreement_tests mint_sensor_leuze_odsl8 mint_sensor_banner_q50 mint_sensor_wenglor_cp08)
