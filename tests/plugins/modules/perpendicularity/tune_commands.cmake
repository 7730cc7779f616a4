# cmake -P script behind the test perpendicularity.tune_commands: `mint tune` as a user runs it, on
# short runs of configs/dfp_sim.yaml (12 s: two steps). Files written and the best configuration
# accepted by `mint check`; the same --seed gives the same search; a search interrupted (as if
# Ctrl-C came after three runs) and resumed by the same command ends as the uninterrupted one; an
# objective that cannot be met is reported with what came closest; wrong input fails at once.
#   -DMINT=<mint> -DMINT_SOURCE_DIR=<src> -DWORK_DIR=<scratch>
cmake_minimum_required(VERSION 3.25)
set(W "${WORK_DIR}")
file(REMOVE_RECURSE "${W}")
file(MAKE_DIRECTORY "${W}")
set(cfg "${MINT_SOURCE_DIR}/configs/dfp_sim.yaml")
set(gain "modules[0].params.compensator.params.gain")
set(band "modules[0].params.compensator.params.fine_band_deg")

function(run out_var rc_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_var} "${out}${err}" PARENT_SCOPE)
  set(${rc_var} "${rc}" PARENT_SCOPE)
endfunction()
function(expect_text text what)
  string(FIND "${text}" "${what}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${what}' in:\n${text}")
  endif()
endfunction()

set(tune "${MINT}" tune "${cfg}" --param "${gain}=0.1..1.0" --param "${band}=0..0.2"
         --objective "rise_time_ms.ry<=200, overshoot_pct.ry<=50" --seeds 2 --budget 6 --duration 12s --jobs 2
         --no-progress)

# 1. A search: files, the best configuration, its summary.
run(out rc ${tune} --out "${W}/a")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint tune: exit code ${rc}\n${out}")
endif()
expect_text("${out}" "6 evaluations (12 runs")
expect_text("${out}" "meets the objective \"rise_time_ms.ry<=200, overshoot_pct.ry<=50\"")
foreach(f best.yaml history.csv result.json)
  if(NOT EXISTS "${W}/a/${f}")
    message(FATAL_ERROR "mint tune wrote no ${f}:\n${out}")
  endif()
endforeach()
file(STRINGS "${W}/a/history.csv" rows)
list(LENGTH rows n)
list(GET rows 0 header)
if(NOT n EQUAL 7)
  message(FATAL_ERROR "history.csv: ${n} lines, expected a header and 6 evaluations")
endif()
expect_text("${header}" "evaluation,${gain},${band},rise_time_ms.ry,rise_time_ms.ry.key,overshoot_pct.ry")
expect_text("${header}" ",objective,feasible,violated,failed_seeds,mean.")
file(READ "${W}/a/result.json" result)
string(JSON feasible GET "${result}" best feasible)
string(JSON evaluations GET "${result}" evaluations)
if(NOT feasible OR NOT evaluations EQUAL 6)
  message(FATAL_ERROR "result.json: feasible ${feasible}, ${evaluations} evaluations")
endif()
file(READ "${W}/a/best.yaml" best)
expect_text("${best}" "# objective: rise_time_ms.ry<=200, overshoot_pct.ry<=50 (met, worst over seeds 1..2)")
run(out rc "${MINT}" check "${W}/a/best.yaml" --dry-run-cycles 0)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint check best.yaml: exit code ${rc}\n${out}")
endif()

# 2. Interrupted after three runs (exit 130, what is done kept), then resumed by the same command:
#    the same history as the uninterrupted search with the same --seed.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env MINT_COMPARE_STOP_AFTER=3 ${tune} --out "${W}/b"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 130 OR NOT EXISTS "${W}/b/history.csv")
  message(FATAL_ERROR "interrupted tune: exit code ${rc} (expected 130)\n${out}${err}")
endif()
expect_text("${err}" "the same command resumes")
run(out rc ${tune} --out "${W}/b")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed tune: exit code ${rc}\n${out}")
endif()
expect_text("${out}" "already finished in this --out")
file(READ "${W}/a/history.csv" ha)
file(READ "${W}/b/history.csv" hb)
if(NOT ha STREQUAL hb)
  message(FATAL_ERROR "the same --seed gave another search:\n${ha}\n---\n${hb}")
endif()

# 3. An objective that cannot be met: said plainly, with the constraint missed most; exit code 1.
run(out rc "${MINT}" tune "${cfg}" --param "${gain}=0.1..1.0" --objective "rise_time_ms.ry<=1, overshoot_pct.ry<=50"
    --seeds 1 --budget 3 --duration 12s --no-progress --out "${W}/c")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "an objective not met: exit code ${rc} (expected 1)\n${out}")
endif()
expect_text("${out}" "the objective \"rise_time_ms.ry<=1, overshoot_pct.ry<=50\" was NOT met in 3 evaluations")
expect_text("${out}" "it misses rise_time_ms.ry<=1 most (rise_time_ms.ry = ")
if(NOT EXISTS "${W}/c/best.yaml")
  message(FATAL_ERROR "no best.yaml for the closest candidate")
endif()

# 4. Wrong input: a range, a typo in the objective, a key no plugin has. Exit code 2, one line each.
run(out rc "${MINT}" tune "${cfg}" --param "${gain}=1..0.1" --objective "overshoot_pct<=1" --out "${W}/d")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "a wrong range: exit code ${rc}\n${out}")
endif()
expect_text("${out}" "mint: error: --param \"${gain}=1..0.1\": column 43: empty range: LO (1) must be below HI (0.1)")
run(out rc "${MINT}" tune "${cfg}" --param "${gain}=0.1..1" --objective "rise_tme_ms<=60" --out "${W}/d")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "a typo in the objective: exit code ${rc}\n${out}")
endif()
expect_text("${out}"
            "mint: error: --objective \"rise_tme_ms<=60\": column 1: unknown metric 'rise_tme_ms' (did you mean rise_time_ms?)")
run(out rc "${MINT}" tune "${cfg}" --param "modules[0].params.compensator.params.gian=0.1..1" --objective "overshoot_pct<=1"
    --out "${W}/d")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "an unknown key: exit code ${rc}\n${out}")
endif()
expect_text("${out}" "perp.compensator.deadbeat: unknown key")
expect_text("${out}" "fails `mint check`")
