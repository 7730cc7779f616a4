# cmake -P script behind the test core.extensions: `mint NAME ...` runs an extension program.
#   -DMINT=<mint> -DECHO_DIR=<folder of the test program mint-echo>
function(run_mint)
  cmake_parse_arguments(ARG "" "RESULT;OUT;ERR" "ARGS" ${ARGN})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${ECHO_DIR}:$ENV{PATH}" "${MINT}" ${ARG_ARGS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${ARG_RESULT} "${rc}" PARENT_SCOPE)
  set(${ARG_OUT} "${out}" PARENT_SCOPE)
  set(${ARG_ERR} "${err}" PARENT_SCOPE)
endfunction()
function(expect what text)
  foreach(needle IN LISTS ARGN)
    string(FIND "${text}" "${needle}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: lacks '${needle}' in:\n${text}")
    endif()
  endforeach()
endfunction()

# The arguments reach the program unchanged, and MINT names the mint that ran it.
run_mint(ARGS echo a "b c" --flag RESULT rc OUT out ERR err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint echo: exit code ${rc}\n${out}${err}")
endif()
string(FIND "${out}" "args: [a][b c][--flag]" at)
if(at EQUAL -1)
  message(FATAL_ERROR "mint echo a 'b c' --flag: the arguments changed:\n${out}")
endif()
expect("mint echo" "${out}" "MINT=${MINT}")

# Its exit code is mint's.
run_mint(ARGS echo --exit 3 RESULT rc OUT out ERR err)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "mint echo --exit 3: exit code ${rc}, expected 3")
endif()

# mint help lists the packages' commands (in-tree ones and the one on PATH), with the package.
run_mint(ARGS help RESULT rc OUT out ERR err)
# (no '[' in the expected texts: CMake lists do not split inside brackets)
expect("mint help" "${out}" "built-in commands:" "experiment" "perpendicularity: " "rsi-sim" "kuka_rsi: "
       "echo" "PATH: ${ECHO_DIR}/mint-echo")

# A command found nowhere: exit code 2, and the message lists where it was looked for.
run_mint(ARGS no-such-command --x RESULT rc OUT out ERR err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "mint no-such-command: exit code ${rc}, expected 2")
endif()
expect("mint no-such-command" "${err}" "'no-such-command' is not a mint command" "no program mint-no-such-command in"
       "lib/mint/tools/perpendicularity" "${ECHO_DIR}")

# A built-in name is never an extension: `mint run --help` is mint's own.
run_mint(ARGS run --help RESULT rc OUT out ERR err)
expect("mint run --help" "${out}" "run the cycle and record every tick")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint run --help: exit code ${rc}, expected 0")
endif()

# A command line that is wrong ends with exit code 2 and CLI11's message, for a built-in and for
# a package's command (CLI11's own codes, 105, 106 ..., never reach the user).
foreach(args "run" "run --no-such-option" "experiment --no-such-option" "plugin-check")
  separate_arguments(argv UNIX_COMMAND "${args}")
  run_mint(ARGS ${argv} RESULT rc OUT out ERR err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "mint ${args}: exit code ${rc}, expected 2\n${out}${err}")
  endif()
  string(LENGTH "${err}" err_length)
  if(err_length EQUAL 0)
    message(FATAL_ERROR "mint ${args}: exit code 2 without a message")
  endif()
endforeach()
message(STATUS "core.extensions: all steps passed")
