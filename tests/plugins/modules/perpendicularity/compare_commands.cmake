# cmake -P script behind the test perpendicularity.compare_commands: `mint compare` as a user runs
# it. A 2 × 2 grid's plan (names, count); an interrupted sweep (as if Ctrl-C came after two runs)
# resumed by the same command; seeds reproducible (a run again with the same seed gives the same
# metrics, another seed others); each run's effective configuration; finished directories
# compared; replay re-estimating with the run's own estimator; a variant that does not load stops
# everything (exit 2); a run that fails stays in comparison.md; a plan's copy collected from itself.
# With -DPARALLEL=<program>, the plan's lines run by GNU parallel and collected.
#   -DMINT=<mint> -DMINT_SOURCE_DIR=<src> -DWORK_DIR=<scratch> [-DPARALLEL=<parallel>]
cmake_minimum_required(VERSION 3.25)
set(W "${WORK_DIR}")
file(REMOVE_RECURSE "${W}")
file(MAKE_DIRECTORY "${W}")
set(cfg "${MINT_SOURCE_DIR}/configs/prototype_sim.yaml")
set(est "modules[0].params.estimator.plugin")
set(dz "modules[0].params.compensator.params.deadband_deg")

function(mint_ok out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(JOIN " " cmd ${ARGN})
    message(FATAL_ERROR "${cmd}: exit code ${rc}\n${out}${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()
function(json_number file key_path out_var)  # key_path: a;b;c
  file(READ "${file}" j)
  string(JSON v GET "${j}" ${key_path})
  set(${out_var} "${v}" PARENT_SCOPE)
endfunction()

# 1. The grid: 2 estimators × 2 dead zones (YAML lists as values) × 2 seeds = 8 command lines.
mint_ok(out "${MINT}" compare "${cfg}" --sweep "${est}=vectorial,tangent" --sweep "${dz}=[0.5,1.5],[0.2,0.6]"
        --seeds 2 --duration 3s --plan "${W}/jobs.txt" --out "${W}/grid")
file(STRINGS "${W}/jobs.txt" lines)
list(LENGTH lines n)
if(NOT n EQUAL 8)
  message(FATAL_ERROR "--plan wrote ${n} command lines, expected 8:\n${out}")
endif()
file(READ "${W}/grid/plan.json" plan)
string(JSON nv LENGTH "${plan}" variants)
set(names "")
foreach(i RANGE 3)
  string(JSON name GET "${plan}" variants ${i} name)
  list(APPEND names "${name}")
endforeach()
set(expected "estimator=vectorial+deadband_deg=0.5_1.5" "estimator=vectorial+deadband_deg=0.2_0.6"
             "estimator=tangent+deadband_deg=0.5_1.5" "estimator=tangent+deadband_deg=0.2_0.6")
if(NOT nv EQUAL 4 OR NOT names STREQUAL expected)
  message(FATAL_ERROR "grid variants: ${nv}: ${names}")
endif()
list(GET lines 7 last)
string(FIND "${last}" "--set 'modules[0].params.compensator.params.deadband_deg=[0.2, 0.6]' --set cycle.seed=2" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the last command line does not set the variant's values and seed:\n${last}")
endif()

# 2. An interrupted sweep (stopped after two runs), then the same command resumes it.
set(sweep "${MINT}" compare "${cfg}" --sweep "${est}=vectorial,tangent" --seeds 2 --duration 7s --jobs 1
          --rank within_tolerance_pct --out "${W}/resume")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env MINT_COMPARE_STOP_AFTER=2 ${sweep} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB_RECURSE done "${W}/resume/*/metrics.json")
list(LENGTH done n)
if(NOT rc EQUAL 130 OR NOT n EQUAL 2)
  message(FATAL_ERROR "interrupted sweep: exit code ${rc}, ${n} runs finished (expected 130, 2)\n${out}${err}")
endif()
mint_ok(out ${sweep})
string(FIND "${out}" "2 of 4 runs already finished in this --out: not run again" at1)
string(FIND "${out}" "2 runs in" at2)
file(GLOB_RECURSE done "${W}/resume/*/metrics.json")
list(LENGTH done n)
if(at1 EQUAL -1 OR at2 EQUAL -1 OR NOT n EQUAL 4 OR NOT EXISTS "${W}/resume/comparison.md")
  message(FATAL_ERROR "resume: ${n} runs, output:\n${out}")
endif()
file(READ "${W}/resume/comparison.md" md)
foreach(text "## Ranking by within_tolerance_pct (%), higher is better" "| rise_time_ms.rx | ms | lower |"
             "| steps.rx.risen |")
  string(FIND "${md}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "comparison.md lacks '${text}':\n${md}")
  endif()
endforeach()
string(FIND "${md}" "wall_time_s" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "comparison.md shows wall_time_s")
endif()

# 3. Seeds: the same seed again gives the same metrics; the other seed other ones.
set(t "${W}/resume/estimator=tangent")
mint_ok(out "${MINT}" experiment "${cfg}" --duration 7s --metrics-only --quiet --no-progress --set "${est}=tangent"
        --set cycle.seed=2 --out "${W}/again")
json_number("${t}/seed-2/metrics.json" "tracking_error_deg;rx;rms" a)
json_number("${W}/again/metrics.json" "tracking_error_deg;rx;rms" b)
json_number("${t}/seed-1/metrics.json" "tracking_error_deg;rx;rms" c)
if(NOT a STREQUAL b OR a STREQUAL c)
  message(FATAL_ERROR "seeds: seed 2 gave ${a} in the sweep and ${b} again; seed 1 ${c}")
endif()

# 4. The effective configuration: the --set values and the seed are in config.yaml.
file(READ "${t}/seed-1/config.yaml" eff)
foreach(text "plugin: tangent" "seed: 1" "# plugins:")
  string(FIND "${eff}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${t}/seed-1/config.yaml lacks '${text}':\n${eff}")
  endif()
endforeach()

# 5. Finished directories compared; the same variant twice is flagged identical.
mint_ok(out "${MINT}" compare "${W}/resume/estimator=vectorial" "${W}/resume/estimator=tangent" "${t}/seed-2"
        "${W}/again" --out "${W}/dirs")
file(READ "${W}/dirs/comparison.md" md)
string(FIND "${md}" "- `estimator=tangent` `seed-2` `again`" at)
if(at EQUAL -1)
  message(FATAL_ERROR "identical runs not flagged:\n${md}")
endif()

# 6. replay uses the run's effective configuration: it re-estimates with tangent by itself.
mint_ok(out "${MINT}" experiment "${cfg}" --duration 2s --quiet --no-progress --set "${est}=tangent" --out "${W}/rec")
mint_ok(out "${MINT}" replay "${W}/rec/run.csv")
string(FIND "${out}" "re-estimated with tangent" at)
if(at EQUAL -1)
  message(FATAL_ERROR "replay did not use the run's estimator:\n${out}")
endif()

# 7. GNU parallel runs the plan's lines; --collect merges them.
if(PARALLEL)
  execute_process(COMMAND "${PARALLEL}" --will-cite --jobs 2 INPUT_FILE "${W}/jobs.txt" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "parallel < jobs.txt: exit code ${rc}\n${out}${err}")
  endif()
  mint_ok(out "${MINT}" compare --collect "${W}/grid")
  file(READ "${W}/grid/comparison.md" md)
  string(FIND "${md}" "8 of 8 runs finished" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "--collect:\n${out}\n${md}")
  endif()
  message(STATUS "perpendicularity.compare_commands: GNU parallel ran the 8 lines of the plan")
else()
  message(STATUS "perpendicularity.compare_commands: GNU parallel not installed, the plan was not run")
endif()
# 8. A variant that does not load (its compensator lacks the required `plugin`): exit 2 with the
#    located error, and nothing runs, not even the variants that would load.
set(good_comp "{plugin: unity_saturation, params: {max_step_deg: 0.5, deadband_deg: [0.5, 1.5]}}")
execute_process(COMMAND "${MINT}" compare "${cfg}" --sweep "modules[0].params.compensator=${good_comp},{params: {max_step_deg: 0.5}}"
                --duration 2s --no-progress --out "${W}/unloadable" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB_RECURSE ran "${W}/unloadable/*log.txt")
string(FIND "${err}" "mint: error: --set 'modules[0].params.compensator={params: {max_step_deg: 0.5}}': perp: modules[0].params.compensator.plugin: missing required key" located)
string(FIND "${err}" "1 of 2 variants do not load (compensator=params_max_step_deg_0.5): nothing was run" said)
string(FIND "${out}${err}" "[info]" info)  # loading 2 variants is not 2 plugins' worth of log lines
if(NOT info EQUAL -1)
  message(FATAL_ERROR "loading the variants logged info lines:\n${out}${err}")
endif()
if(NOT rc EQUAL 2 OR ran OR located EQUAL -1 OR said EQUAL -1)
  message(FATAL_ERROR "a variant that does not load: exit code ${rc} (expected 2), runs ${ran}\n${out}${err}")
endif()

# 9. A run that fails once running (its metrics.json cannot be written: a directory is in the
#    way) stays in comparison.md, marked failed, with its error; the command exits with 1.
file(MAKE_DIRECTORY "${W}/failing/estimator=tangent/seed-2017/metrics.json.tmp")
execute_process(COMMAND "${MINT}" compare "${cfg}" --sweep "${est}=vectorial,tangent" --duration 2s --no-progress
                --rank within_tolerance_pct --out "${W}/failing" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${W}/failing/comparison.md" md)
foreach(text "## Failed runs" "| estimator=tangent | 2017 | experiment: cannot write " "| 2 | estimator=tangent | failed |")
  string(FIND "${md}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "a failed run: exit code ${rc}; comparison.md lacks '${text}':\n${md}")
  endif()
endforeach()
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a failed run: exit code ${rc}, expected 1\n${out}${err}")
endif()

# 10. A plan's directory copied elsewhere (as from a cluster's scratch disk) is collected from the
#     copy: plan.json's run directories are relative to it. The original is removed first.
mint_ok(out "${MINT}" compare "${cfg}" --sweep "${est}=vectorial,tangent" --duration 2s --plan "${W}/move.txt"
        --out "${W}/scratch/est")
file(STRINGS "${W}/move.txt" lines)
foreach(line IN LISTS lines)
  mint_ok(out sh -c "${line}")
endforeach()
file(COPY "${W}/scratch/est" DESTINATION "${W}/home")
file(REMOVE_RECURSE "${W}/scratch")
mint_ok(out "${MINT}" compare --collect "${W}/home/est")
file(READ "${W}/home/est/comparison.md" md)
string(FIND "${md}" "2 of 2 runs finished" at)
if(at EQUAL -1)
  message(FATAL_ERROR "--collect of a moved copy:\n${out}\n${md}")
endif()
message(STATUS "perpendicularity.compare_commands: all steps passed")
