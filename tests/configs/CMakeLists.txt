# Tests of configs/: every shipped run configuration loads and validates with its plugins.
add_test(NAME configs.all_pass_mint_check
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_all.cmake)
set_tests_properties(configs.all_pass_mint_check PROPERTIES TIMEOUT 120)

# `mint run` of every offline configuration without --cycles ends by itself or is refused at once
# (the paper's patterns run to their end: about a minute of CPU).
add_test(NAME configs.offline_runs_end
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DOUT=${PROJECT_BINARY_DIR}/test-output/configs -P ${CMAKE_CURRENT_SOURCE_DIR}/offline_runs_end.cmake)
set_tests_properties(configs.offline_runs_end PROPERTIES TIMEOUT 900)
