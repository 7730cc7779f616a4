# The `mint` program: the generic commands only (run, check, plugins, plugin-check, new-plugin,
# help). It names no module and links no plugin library; the commands of plugin packages are
# programs of their own that it runs (extensions.hpp).
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(mint ${app_sources})
target_link_libraries(mint PRIVATE mint_core mint::cli CLI11::CLI11 mint_warnings)
target_link_libraries(mint PRIVATE mint_testkit mint_alloc_counter)  # plugin-check: contract checks (no GoogleTest), allocation counting
install(TARGETS mint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT mint)
