# Included by the cmake -P scripts of the SDK's install tests: a fresh WORK_DIR, `step()` (run a
# command, fail on a non-zero exit or on missing text in its output) and `install_mint()`
# (this build installed component by component into WORK_DIR/prefix, as a package would).
cmake_minimum_required(VERSION 3.25)

set(prefix "${WORK_DIR}/prefix")
set(mint "${prefix}/bin/mint")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# A sanitizer build's installed static libraries (sensor_model, alloc_counter) need the sanitizer's
# runtime where they are linked: `cmake -S ... ${sanitize_args}` (empty in the normal build; the
# author's own code is compiled as usual).
set(sanitize_args "")
if(SANITIZE)
  foreach(kind EXE_LINKER_FLAGS SHARED_LINKER_FLAGS MODULE_LINKER_FLAGS)
    list(APPEND sanitize_args "-DCMAKE_${kind}_INIT=-fsanitize=${SANITIZE}")
  endforeach()
endif()

# step(NAME COMMAND cmd args... [EXPECT text...]): the output is in step_output afterwards.
function(step name)
  cmake_parse_arguments(ARG "" "" "COMMAND;EXPECT" ${ARGN})
  message(STATUS "==> ${name}")
  execute_process(COMMAND ${ARG_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${WORK_DIR}")
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit code ${rc}")
  endif()
  foreach(expected IN LISTS ARG_EXPECT)
    string(FIND "${out}" "${expected}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${name}: the output lacks '${expected}'")
    endif()
  endforeach()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# install_mint(component...): cmake --install of MINT_BINARY_DIR into ${prefix}.
function(install_mint)
  foreach(component IN LISTS ARGN)
    step("install ${component} into ${prefix}"
         COMMAND ${CMAKE_COMMAND} --install "${MINT_BINARY_DIR}" --prefix "${prefix}" --component ${component})
  endforeach()
endfunction()

# expect_files(DIR file...): each exists below DIR.
function(expect_files dir)
  foreach(f IN LISTS ARGN)
    if(NOT EXISTS "${dir}/${f}")
      message(FATAL_ERROR "missing: ${dir}/${f}")
    endif()
  endforeach()
endfunction()
