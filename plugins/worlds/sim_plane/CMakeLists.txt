# The simulated world (pattern reader, plane motion, clock, channels) as a static library, so tests
# can check it directly; the world plugin sim_plane links it.
add_library(mint_sim_world STATIC plane_pattern.cpp plane_motion.cpp world_block.cpp surface.cpp surface_world.cpp)
target_include_directories(mint_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mint_sim_world PUBLIC mint::sdk PRIVATE mint_plane_math mint_warnings fmt::fmt)
set_target_properties(mint_sim_world PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                VISIBILITY_INLINES_HIDDEN OFF)

mint_add_plugin(sim_plane KIND world SOURCES sim_plane.cpp LIBRARIES mint_sim_world)
