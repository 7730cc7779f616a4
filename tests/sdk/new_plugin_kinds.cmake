# cmake -P script behind the sdk_new_plugin_kinds test (see CMakeLists.txt): installs this build
# into a prefix, has the installed `mint new-plugin` write a skeleton of every kind, builds them
# all out of tree against the installed package with warnings as errors, runs each skeleton's
# own contract test and `mint plugin-check` on each built plugin.
include("${CMAKE_CURRENT_LIST_DIR}/installed_mint.cmake")
set(skeletons "${WORK_DIR}/skeletons")
set(build "${WORK_DIR}/skeletons-build")
file(MAKE_DIRECTORY "${skeletons}")
install_mint(mint plugins sdk)

set(kinds sensor filter estimator compensator robot module world)
# One folder per skeleton, as `mint new-plugin` writes it, and a parent project that builds all
# seven in one go (each keeps its own project() and find_package(mint)).
set(parent "cmake_minimum_required(VERSION 3.25)\nproject(skeletons LANGUAGES CXX)\nenable_testing()\n")
foreach(kind IN LISTS kinds)
  step("mint new-plugin ${kind} acme_${kind}" COMMAND "${mint}" new-plugin ${kind} acme_${kind}
       --dir "${skeletons}/acme_${kind}" EXPECT "wrote" "acme_${kind}.cpp")
  expect_files("${skeletons}/acme_${kind}" CMakeLists.txt acme_${kind}.cpp README.md
               test/acme_${kind}_contract_test.cpp)
  string(APPEND parent "add_subdirectory(acme_${kind})\n")
endforeach()
file(WRITE "${skeletons}/CMakeLists.txt" "${parent}")

step("configure the seven skeletons against the installed package"
     COMMAND ${CMAKE_COMMAND} -S "${skeletons}" -B "${build}" -G "${GENERATOR}" -DCMAKE_PREFIX_PATH=${prefix}
             -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
             "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror")
step("build them" COMMAND ${CMAKE_COMMAND} --build "${build}" -j2)
step("each skeleton's own contract test" COMMAND ${CMAKE_CTEST_COMMAND} --test-dir "${build}" --output-on-failure
     EXPECT "100% tests passed, 0 tests failed out of 7")

# `mint plugin-check` on every built file, with the params each skeleton requires.
set(params_sensor "{source: {kind: fixed, distance_mm: 100}}")
set(params_filter "{}")
set(params_estimator "{}")
set(params_compensator "{max_step_deg: 0.1}")
set(params_robot "{max_step_rotation_deg: 0.5, max_step_translation_mm: 8}")
set(params_module "{gain: 0.5}")
set(params_world "{plane_z_mm: 700}")
foreach(kind IN LISTS kinds)
  step("mint plugin-check mint_${kind}_acme_${kind}.so"
       COMMAND "${mint}" plugin-check "${build}/acme_${kind}/mint_${kind}_acme_${kind}.so" --params "${params_${kind}}"
       EXPECT "plugin-check: ${kind} 'acme_${kind}'" " 0 failed")
endforeach()
message(STATUS "sdk_new_plugin_kinds: all steps passed")
