# Calibration of a measuring module from data: sensor offset and gain from gauge-block readings,
# sensor beam poses (F_H_Si) from readings on a flat plate at known robot poses, and simulated
# data sets to try both. Used by `mint calibrate` (tools/cmd_calibrate.cpp).
add_library(mint_calibration STATIC
  src/offsets.cpp
  src/plate_readings.cpp
  src/pose_fit.cpp
  src/pose_set_check.cpp
  src/simulate.cpp
  src/snippets.cpp
)
target_include_directories(mint_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mint_calibration PUBLIC mint::sdk Eigen3::Eigen PRIVATE fmt::fmt mint_warnings)
