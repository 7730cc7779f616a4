# The surface models as a static library (tests check them on closed forms), linked into the plugin.
add_library(mint_surface_fit_math STATIC surface_models.cpp)
target_include_directories(mint_surface_fit_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mint_surface_fit_math PUBLIC mint::sdk PRIVATE mint_warnings)
set_target_properties(mint_surface_fit_math PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                       VISIBILITY_INLINES_HIDDEN ON)

mint_add_plugin(surface_fit KIND estimator SOURCES surface_fit.cpp LIBRARIES mint_surface_fit_math mint_plane_math)
