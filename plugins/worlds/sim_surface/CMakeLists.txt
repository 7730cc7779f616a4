# The curved-surface world. Its surface block and the CAD mesh (assimp reads it, Embree casts the
# beams on it) are a static library so tests and benchmarks can use them directly.
# Debian's libassimp-dev and libembree-dev (scripts/install-deps.sh), found as plain libraries:
# their CMake configs pull in more than a world needs.
find_library(MINT_ASSIMP_LIBRARY NAMES assimp REQUIRED)
find_path(MINT_ASSIMP_INCLUDE assimp/Importer.hpp REQUIRED)
find_library(MINT_EMBREE_LIBRARY NAMES embree3 REQUIRED)
find_path(MINT_EMBREE_INCLUDE embree3/rtcore.h REQUIRED)
add_library(mint_sim_surface STATIC surface_block.cpp mesh_surface.cpp panel_mesh.cpp hole_program.cpp)
target_include_directories(mint_sim_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mint_sim_surface PUBLIC mint_sim_world mint::sdk PRIVATE ${MINT_ASSIMP_LIBRARY} ${MINT_EMBREE_LIBRARY} fmt::fmt mint_warnings)
target_include_directories(mint_sim_surface SYSTEM PRIVATE ${MINT_ASSIMP_INCLUDE} ${MINT_EMBREE_INCLUDE})
set_target_properties(mint_sim_surface PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN OFF)

mint_add_plugin(sim_surface KIND world SOURCES sim_surface.cpp LIBRARIES mint_sim_surface
                LIVE_LAYOUT live_layout.json)  # its panels in the live view (docs/live.md)

# The generator of the shipped example mesh (configs/meshes/panel_600x400.obj; a test compares).
add_executable(mint-make-panel-mesh tools/make_panel_mesh.cpp)
target_link_libraries(mint-make-panel-mesh PRIVATE mint_sim_surface mint_warnings)
set_target_properties(mint-make-panel-mesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
