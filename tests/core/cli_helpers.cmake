# Shared by the cmake -P scripts of tests/core that run the mint command: expect_in(TEXT WHAT
# WHERE) fails unless TEXT holds WHAT, expect_not_in(TEXT WHAT WHERE) when it does; mint(RC ARGS...) runs `mint ARGS` in ROOT, fails unless it
# exits with RC, and leaves its output in `out` and `err`.   Needs -DMINT=<mint> -DROOT=<src>.
function(expect_in text what where)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${where}: expected '${what}' in:\n${text}")
  endif()
endfunction()
function(expect_not_in text what where)
  string(FIND "${text}" "${what}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${where}: did not expect '${what}' in:\n${text}")
  endif()
endfunction()
function(mint expected_rc)
  execute_process(COMMAND "${MINT}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${ROOT}")
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "mint ${ARGN}: exit code ${rc}, expected ${expected_rc}\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
