# cmake -P script behind the test configs.all_pass_mint_check: every run configuration under
# configs/ (not the target-plane patterns) passes `mint check`.
#   -DMINT=<mint> -DMINT_SOURCE_DIR=<src>
file(GLOB_RECURSE configs RELATIVE "${MINT_SOURCE_DIR}" "${MINT_SOURCE_DIR}/configs/*.yaml")
set(failed "")
set(n 0)
foreach(c IN LISTS configs)
  if(c MATCHES "^configs/patterns/")
    continue()
  endif()
  math(EXPR n "${n} + 1")
  execute_process(COMMAND "${MINT}" check "${c}" WORKING_DIRECTORY "${MINT_SOURCE_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(SEND_ERROR "mint check ${c}: exit code ${rc}\n${err}")
    list(APPEND failed "${c}")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "configurations that do not pass mint check: ${failed}")
endif()
message(STATUS "configs.all_pass_mint_check: ${n} configurations")
