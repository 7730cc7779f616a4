# cmake -P script behind the test perpendicularity.experiment_commands: `mint experiment`, a
# command of the package, runs a short experiment; `mint experiment --analyse-only` on a copy of
# its run.csv and summary.json writes the same metrics.json (the analysis of a recorded run is the
# experiment's own); the configuration comes from summary.json.
#   -DMINT=<mint> -DMINT_SOURCE_DIR=<src> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/recorded")
execute_process(COMMAND "${MINT}" experiment "${MINT_SOURCE_DIR}/configs/prototype_sim.yaml" --duration 4s
                        --out "${WORK_DIR}/experiment" --quiet --no-progress
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/experiment/metrics.json")
  message(FATAL_ERROR "mint experiment: exit code ${rc}\n${out}${err}")
endif()
file(COPY "${WORK_DIR}/experiment/run.csv" "${WORK_DIR}/experiment/summary.json" DESTINATION "${WORK_DIR}/recorded")
execute_process(COMMAND "${MINT}" experiment --analyse-only "${WORK_DIR}/recorded"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint experiment --analyse-only: exit code ${rc}\n${out}${err}")
endif()
file(READ "${WORK_DIR}/experiment/metrics.json" a)
file(READ "${WORK_DIR}/recorded/metrics.json" b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "--analyse-only wrote another metrics.json than the experiment's own")
endif()
if(NOT EXISTS "${WORK_DIR}/recorded/report.md")
  message(FATAL_ERROR "--analyse-only wrote no report.md")
endif()
# --out OUT: the outputs go to OUT, the recorded run is left as it was.
execute_process(COMMAND "${MINT}" experiment --analyse-only "${WORK_DIR}/recorded" --out "${WORK_DIR}/analysed"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/analysed/metrics.json" OR NOT EXISTS "${WORK_DIR}/analysed/report.md")
  message(FATAL_ERROR "--analyse-only DIR --out OUT: exit code ${rc}, OUT holds no metrics.json/report.md\n${out}${err}")
endif()
file(READ "${WORK_DIR}/analysed/metrics.json" c)
if(NOT a STREQUAL c)
  message(FATAL_ERROR "--analyse-only --out wrote another metrics.json")
endif()
# A directory without summary.json needs the configuration named: said, exit code 2.
file(MAKE_DIRECTORY "${WORK_DIR}/bare")
execute_process(COMMAND "${MINT}" experiment --analyse-only "${WORK_DIR}/bare"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "summary.json: not found; name the run's configuration" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "--analyse-only without summary.json: exit code ${rc}, message:\n${err}")
endif()
message(STATUS "perpendicularity.experiment_commands: all steps passed")
