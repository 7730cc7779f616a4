# The perpendicularity package's commands, one program each (mint-<name>; `mint <name>` runs it).
# Their bodies are one static library; each program is a three-line main.
add_library(mint_perpendicularity_tools STATIC
  perp_tools.cpp run_pool.cpp cmd_experiment.cpp cmd_compare.cpp cmd_tune.cpp cmd_budget.cpp curvature_budget.cpp cmd_estimate.cpp cmd_calibrate.cpp cmd_replay.cpp cmd_holes.cpp hole_records.cpp)
target_link_libraries(mint_perpendicularity_tools
  PUBLIC mint::cli mint_perpendicularity_core mint_experiment mint_calibration
  PRIVATE nlohmann_json::nlohmann_json mint_warnings)

set(summaries
  "experiment|run the paper's experiment offline (or --analyse-only DIR): run.csv, metrics.json, plots, report.md"
  "compare|run the experiment for several variants and compare their metrics"
  "budget|error budget of the sensor layout (Eq. 2, Eq. 3, Monte Carlo, principle error on curved skins, best spot radius)"
  "estimate|estimate the plane for given raw distances (perpendicularity module)"
  "calibrate|calibrate sensors: offsets and gains (gauge blocks), beam poses (flat plate)"
  "replay|re-estimate a recorded run's distances with another estimator"
  "holes|a part program's run, hole by hole: holes.csv, holes.md, charts, two parts compared"
  "tune|search parameters of a configuration toward an objective on its metrics, over seeds")
foreach(entry IN LISTS summaries)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 summary)
  mint_add_extension(${name} PACKAGE perpendicularity SUMMARY "${summary}"
                     SOURCES ${name}_main.cpp LIBRARIES mint_perpendicularity_tools)
endforeach()
