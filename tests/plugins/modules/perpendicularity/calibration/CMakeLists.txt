# Tests of plugins/modules/perpendicularity/calibration: gauge-block offsets and gains, plate-based
# beam poses, the pose-set checks, the simulators, the YAML snippets.
mint_add_test(mint_calibration_tests
  SOURCES offsets_test.cpp pose_fit_test.cpp pose_set_check_test.cpp snippets_test.cpp
  LIBRARIES mint_calibration)
