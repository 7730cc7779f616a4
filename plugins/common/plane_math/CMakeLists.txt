# Shared geometry of the plane estimators (paper Eq. 4-6, docs/conventions.md §Plane frame) and
# the rotation-step helpers of the compensators. Static and position independent: each plugin links its own copy, with hidden
# symbols so two plugins in one process never clash.
add_library(mint_plane_math STATIC
  src/beams.cpp
  src/spots.cpp
  src/tilt.cpp
  src/plane_frame.cpp
  src/plane_fit.cpp
  src/estimate.cpp
  src/rotation_step.cpp
)
target_include_directories(mint_plane_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mint_plane_math PUBLIC mint::sdk PRIVATE mint_warnings)
set_target_properties(mint_plane_math PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                 CXX_VISIBILITY_PRESET hidden
                                                 VISIBILITY_INLINES_HIDDEN ON)
