# Tests of configs/: every shipped run configuration loads and validates with its plugins.
add_test(NAME configs.all_pass_mint_check
         COMMAND ${CMAKE_COMMAND} -DMINT=$<TARGET_FILE:mint> -DMINT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_all.cmake)
set_tests_properties(configs.all_pass_mint_check PROPERTIES TIMEOUT 120)
