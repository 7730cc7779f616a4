# The perpendicularity package: the module plugin, its libraries and its commands.
#   (this folder)  the module: layout reader, correction law, sensor-fault detectors, the plugin
#   experiment/    the paper's experiment outside the loop: metrics, plots, report, error budget
#   calibration/   sensor offsets and gains, sensor poses from a flat plate
#   tools/         the package's commands: mint experiment, compare, budget, estimate, calibrate,
#                  replay, tune (programs mint-<name>, which `mint <name>` runs)
# The layout reader, correction law and sensor-fault detectors are a static library of their own,
# shared with the commands and tested directly.
add_library(mint_perpendicularity_core STATIC layout.cpp correction_law.cpp fault_detector.cpp principle_error.cpp)
target_include_directories(mint_perpendicularity_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mint_perpendicularity_core PUBLIC mint::sdk PRIVATE mint_warnings fmt::fmt)
set_target_properties(mint_perpendicularity_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

mint_add_plugin(perpendicularity KIND module SOURCES perpendicularity.cpp
                LIBRARIES mint_perpendicularity_core mint_plane_math
                LIVE_LAYOUT live_layout.json)  # its panels in the live view (docs/live.md)

add_subdirectory(experiment)
add_subdirectory(calibration)
add_subdirectory(tools)
