# cmake -P script behind the test perpendicularity.curved_commands: the curved-skin work as a user
# runs it. `mint estimate` on the exact distances of a square tool over a R 2 m fuselage (the
# paper's layout: 1.432992 deg with vectorial, 0 with surface_fit and the part's radius);
# `mint budget --radius 2000` (the principle error, the spot-radius table and plot); `mint check`
# of the DFP's L layout on the fuselage (the principle-error warning naming the fixes) and of
# configs/fuselage_sim.yaml (no warning); bad input (a drilling point outside the layout, a
# radius <= 0) refused with exit 2 and the key.
#   -DMINT=<mint> -DMINT_SOURCE_DIR=<src> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
set(proto "${MINT_SOURCE_DIR}/configs/prototype_sim.yaml")
set(fuselage "${MINT_SOURCE_DIR}/configs/fuselage_sim.yaml")
function(expect_in text fragment what)
  string(FIND "${text}" "${fragment}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: '${fragment}' not in:\n${text}")
  endif()
endfunction()
# S2 100 mm along x reads R - sqrt(R^2 - 100^2) = 2.501564456 mm further on R 2000 mm.
execute_process(COMMAND "${MINT}" estimate "${proto}" --distances 150,152.501564456182,150
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_in("${out}" "theta_ry:   -1.432992 deg" "mint estimate, vectorial (exit ${rc})")
expect_in("${out}" "at:         the spot of S1" "mint estimate, vectorial")
execute_process(COMMAND "${MINT}" estimate "${proto}" --distances 150,152.501564456182,150
                --set "modules[0].params.estimator={plugin: surface_fit, params: {model: cylinder, radius_mm: 2000, axis: y}}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_in("${out}" "theta_ry:   0.000000 deg" "mint estimate, surface_fit (exit ${rc}) ${err}")
expect_in("${out}" "std:        " "mint estimate, surface_fit's deviation")
execute_process(COMMAND "${MINT}" estimate "${fuselage}" --distances 80.1,80,80.1,80 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_in("${out}" "\"at\":\"drill_point\"" "mint estimate --json on the fuselage (exit ${rc}) ${err}")
# The budget.
execute_process(COMMAND "${MINT}" budget "${proto}" --radius 2000 --out "${WORK_DIR}/budget" --samples 2000
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint budget --radius 2000: exit ${rc}\n${out}${err}")
endif()
expect_in("${out}" "--radius 2000: cylinder along y              rx  -0.00000  ry  -1.43299" "mint budget")
expect_in("${out}" "spot radius that minimises principle" "mint budget")
foreach(f spot_radius.csv spot_radius_best.csv spot_radius.gp)
  if(NOT EXISTS "${WORK_DIR}/budget/${f}")
    message(FATAL_ERROR "mint budget wrote no ${f}")
  endif()
endforeach()
execute_process(COMMAND "${MINT}" budget "${proto}" --radius -5 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "mint budget --radius -5: exit ${rc}, expected 2\n${err}")
endif()
expect_in("${err}" "--radius: expected a radius > 0 mm, got -5" "mint budget --radius -5")
# mint check: the DFP's L layout and vectorial on the fuselage warns; the shipped one does not.
execute_process(COMMAND "${MINT}" check "${fuselage}"
                --set "modules[0].params.sensors=[{name: S1, plugin: wenglor_cp08, pose: {xyz_mm: [0, 0, 0]}, params: {source: sim}}, {name: S2, plugin: wenglor_cp08, pose: {xyz_mm: [20, 0, 0]}, params: {source: sim}}, {name: S3, plugin: wenglor_cp08, pose: {xyz_mm: [0, 20, 0]}, params: {source: sim}}]"
                --set "modules[0].params.estimator={plugin: vectorial}" --set "modules[0].params.shadow_estimators=[]"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_in("${err}" "perp: on the simulated part this layout reads a tilt of (0.000, 0.286) deg" "mint check (exit ${rc})")
expect_in("${err}" "Fixes: the drilling point at the layout's centre" "mint check")
expect_in("${out}" "is valid, with 1 warning(s) above" "mint check")
execute_process(COMMAND "${MINT}" check "${fuselage}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_in("${out}" "ok: ${fuselage} is valid" "mint check configs/fuselage_sim.yaml (exit ${rc}) ${err}")
string(FIND "${err}" "principle error" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "configs/fuselage_sim.yaml warns:\n${err}")
endif()
# A drilling point outside the layout: exit 2, at the key.
execute_process(COMMAND "${MINT}" check "${fuselage}" --set "modules[0].params.drill_point_mm=[40, 0]"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "drill point outside the layout: exit ${rc}\n${err}")
endif()
expect_in("${err}" "--set modules[0].params.drill_point_mm=[40, 0]: perp: (40, 0) mm lies outside the sensors' layout" "outside")
message(STATUS "perpendicularity.curved_commands: all steps passed")
