# cmake -P script behind the test perpendicularity.plugin_path_commands: every command of the
# perpendicularity package takes --plugin-path and uses it. EXTRA holds extra_laser (a sensor
# found nowhere else), FAULTY the test estimator `faulty` (a fixed 2° tilt): each command is run
# with S1 replaced by extra_laser (and the estimator by faulty where it has one) and must show it;
# without --plugin-path the same command fails naming the plugin.
#   -DMINT=<mint> -DMINT_SOURCE_DIR=<src> -DWORK_DIR=<scratch> -DEXTRA=<dir> -DFAULTY=<dir>
cmake_minimum_required(VERSION 3.25)
set(W "${WORK_DIR}")
file(REMOVE_RECURSE "${W}")
file(MAKE_DIRECTORY "${W}")
set(cfg "${MINT_SOURCE_DIR}/configs/prototype_sim.yaml")
set(s1 "modules[0].params.sensors[0].plugin=extra_laser")
set(est "modules[0].params.estimator.plugin")
set(paths --plugin-path "${EXTRA}" --plugin-path "${FAULTY}")

function(expect what rc_expected)  # expect(<name> <rc> COMMAND ... [EXPECT text...])
  cmake_parse_arguments(A "" "" "COMMAND;EXPECT" ${ARGN})
  execute_process(COMMAND ${A_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(JOIN " " cmd ${A_COMMAND})
  if(NOT rc EQUAL rc_expected)
    message(FATAL_ERROR "${what}: exit code ${rc}, expected ${rc_expected}\n${cmd}\n${out}${err}")
  endif()
  foreach(text IN LISTS A_EXPECT)
    string(FIND "${out}${err}" "${text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: no '${text}' in the output of\n${cmd}\n${out}${err}")
    endif()
  endforeach()
endfunction()

expect("budget without --plugin-path" 2 COMMAND "${MINT}" budget "${cfg}" --set "${s1}" EXPECT "extra_laser")
expect("budget" 0 COMMAND "${MINT}" budget "${cfg}" --set "${s1}" --plugin-path "${EXTRA}"
       EXPECT "S1: extra_laser sigma 0.0500 mm, range 30 to 330 mm")
expect("estimate" 0 COMMAND "${MINT}" estimate "${cfg}" --set "${s1}" ${paths} --estimator faulty
       --distances 150.2,148.8,150.4 EXPECT "estimator:  faulty" "theta_rx:   2.000000 deg")
expect("calibrate simulate-poses without --plugin-path" 2
       COMMAND "${MINT}" calibrate simulate-poses --config "${cfg}" --set "${s1}" --out "${W}/plate.csv"
       EXPECT "extra_laser")
expect("calibrate simulate-poses" 0 COMMAND "${MINT}" calibrate simulate-poses --config "${cfg}" --set "${s1}"
       --plugin-path "${EXTRA}" --out "${W}/plate.csv")
expect("experiment" 0 COMMAND "${MINT}" experiment "${cfg}" --set "${s1}" --set "${est}=faulty" ${paths}
       --duration 2s --quiet --no-progress --out "${W}/exp")
file(READ "${W}/exp/config.yaml" eff)
foreach(text "plugin: extra_laser" "plugin: faulty")
  string(FIND "${eff}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "experiment: the run's config.yaml lacks '${text}'")
  endif()
endforeach()
expect("replay without --plugin-path" 2 COMMAND "${MINT}" replay "${W}/exp/run.csv" EXPECT "extra_laser")
expect("replay" 0 COMMAND "${MINT}" replay "${W}/exp/run.csv" ${paths} EXPECT "re-estimated with faulty")
expect("compare without --plugin-path" 2
       COMMAND "${MINT}" compare "${cfg}" --set "${s1}" --sweep "${est}=tangent,faulty" --duration 2s
       --out "${W}/cmp0" --no-progress EXPECT "extra_laser" "2 of 2 variants do not load")
expect("compare" 0 COMMAND "${MINT}" compare "${cfg}" --set "${s1}" --sweep "${est}=tangent,faulty" ${paths}
       --duration 2s --out "${W}/cmp" --no-progress EXPECT "2 runs in")
file(GLOB runs "${W}/cmp/*/seed-*/metrics.json")
list(LENGTH runs n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "compare --plugin-path: ${n} runs finished, expected 2")
endif()
set(dfp "${MINT_SOURCE_DIR}/configs/dfp_sim.yaml")
expect("tune" 0 COMMAND "${MINT}" tune "${dfp}" --set "${s1}" --plugin-path "${EXTRA}"
       --param "modules[0].params.compensator.params.gain=0.1..1.0" --objective "rise_time_ms.ry<=2000" --seeds 1
       --budget 2 --duration 12s --jobs 2 --no-progress --out "${W}/tune" EXPECT "2 evaluations (2 runs")
file(READ "${W}/tune/best.yaml" best)
string(FIND "${best}" "plugin: extra_laser" at)
if(at EQUAL -1)
  message(FATAL_ERROR "tune: best.yaml lacks extra_laser")
endif()
message(STATUS "perpendicularity.plugin_path_commands: all steps passed")
