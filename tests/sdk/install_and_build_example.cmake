# cmake -P script behind the sdk_install_example test (see CMakeLists.txt).
cmake_minimum_required(VERSION 3.25)

include("${CMAKE_CURRENT_LIST_DIR}/installed_mint.cmake")
set(example_build "${WORK_DIR}/example-build")

# The components a plugin author needs (a plain `cmake --install` installs them all).
install_mint(mint plugins tools sdk)
expect_files("${prefix}" bin/mint include/mint/sdk/plugin.hpp include/mint/testkit/sensor_checks.hpp
             lib/cmake/mint/mintConfig.cmake lib/cmake/mint/MintPlugin.cmake lib/mint/plugins/mint_robot_sim_kuka.so
             lib/mint/tools/perpendicularity/mint-experiment lib/mint/tools/perpendicularity/mint-experiment.summary
             lib/mint/plugins/mint_world_sim_plane.so include/mint/sdk/world.hpp include/mint/testkit/world_checks.hpp
             include/mint/sensor_model/datasheet_sensor.hpp lib/libmint_sensor_model.a
             share/mint/examples/CMakeLists.txt share/mint/examples/acme_laser/acme_laser.cpp)

# The installed examples, copied to a folder of the author's own.
file(COPY "${prefix}/share/mint/examples/" DESTINATION "${WORK_DIR}/examples")
step("configure the example against the installed package"
     COMMAND ${CMAKE_COMMAND} -S "${WORK_DIR}/examples" -B "${example_build}" -G "${GENERATOR}"
             -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
             -DACME_BUILD_TESTS=OFF ${sanitize_args})
step("build the example" COMMAND ${CMAKE_COMMAND} --build "${example_build}" -j2)

set(mint "${prefix}/bin/mint")
# Building needed nothing but CMAKE_PREFIX_PATH; running needs the build folder on the plugin
# search path: --plugin-path here, MINT_PLUGIN_PATH for the package's command below.
step("mint plugins lists the out-of-tree plugins" COMMAND "${mint}" plugins --plugin-path "${example_build}"
     EXPECT "acme_laser" "acme_square_stop" "${example_build}")
step("mint plugin-check acme_laser" COMMAND "${mint}" plugin-check acme_laser --plugin-path "${example_build}"
     EXPECT " 0 failed")
step("mint plugin-check on the file" COMMAND "${mint}" plugin-check "${example_build}/mint_sensor_acme_laser.so"
     EXPECT "passed       sample() does not allocate" "passed       wire signals decode through the declared output stage")
step("mint run with the example plugins" COMMAND "${mint}" run "${WORK_DIR}/examples/acme_sim.yaml"
     --plugin-path "${example_build}" --cycles 1500 --out "${WORK_DIR}/run" EXPECT "a module requested stop")
set(ENV{MINT_PLUGIN_PATH} "${example_build}")
# The package's own command, found through MINT_PLUGIN_PATH: no change to mint.
step("mint acme-stats, the example package's command" COMMAND "${mint}" acme-stats "${WORK_DIR}/run"
     EXPECT "stop: " " acted 1;")
step("mint help lists the commands of the packages" COMMAND "${mint}" help
     EXPECT "acme-stats" "acme: " "experiment" "perpendicularity: ")
step("an installed package command runs from the installed tree" COMMAND "${mint}" estimate
     "${MINT_SOURCE_DIR}/configs/prototype_sim.yaml" --distances 150.2,148.8,150.4 EXPECT "deg")
step("mint new-plugin writes a skeleton" COMMAND "${mint}" new-plugin sensor acme_probe --dir "${WORK_DIR}/acme_probe"
     EXPECT "CMakeLists.txt")
expect_files("${WORK_DIR}/acme_probe" CMakeLists.txt acme_probe.cpp README.md test/acme_probe_contract_test.cpp)
# The new sensor beside the example, built with nothing but CMAKE_PREFIX_PATH, checked, and run in
# the example's configuration in place of acme_laser.
unset(ENV{MINT_PLUGIN_PATH})
step("configure the new sensor" COMMAND ${CMAKE_COMMAND} -S "${WORK_DIR}/acme_probe" -B "${WORK_DIR}/acme_probe/build"
     -G "${GENERATOR}" -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${sanitize_args})
step("build the new sensor" COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/acme_probe/build" -j2)
step("mint plugin-check the new sensor" COMMAND "${mint}" plugin-check
     "${WORK_DIR}/acme_probe/build/mint_sensor_acme_probe.so" EXPECT "13 passed, 0 failed, 0 not checked")
step("mint run with the new sensor" COMMAND "${mint}" run "${WORK_DIR}/examples/acme_sim.yaml"
     --plugin-path "${example_build}" --plugin-path "${WORK_DIR}/acme_probe/build"
     --set "modules[0].params.sensors[1].plugin=acme_probe" --cycles 1500 --out "${WORK_DIR}/run-probe"
     EXPECT "a module requested stop")
message(STATUS "sdk_install_example: all steps passed")
