# The `mint` program: the generic commands only (run, check, plugins, plugin-check, new-plugin,
# help). It names no module and links no plugin library; the commands of plugin packages are
# programs of their own that it runs (extensions.hpp).
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# The new-plugin skeletons (sdk/templates), embedded at build time (plugin_templates.hpp).
set(template_dir "${PROJECT_SOURCE_DIR}/sdk/templates")
file(GLOB_RECURSE template_files CONFIGURE_DEPENDS "${template_dir}/*.in")
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/plugin_templates.cpp"
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE_DIR=${template_dir} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/plugin_templates.cpp
          -P "${template_dir}/embed_templates.cmake"
  DEPENDS ${template_files} "${template_dir}/embed_templates.cmake"
  COMMENT "Embedding the new-plugin skeletons of sdk/templates")
add_executable(mint ${app_sources} "${CMAKE_CURRENT_BINARY_DIR}/plugin_templates.cpp")
target_include_directories(mint PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mint PRIVATE mint_core mint::cli CLI11::CLI11 mint_warnings)
target_link_libraries(mint PRIVATE mint_testkit mint_alloc_counter)  # plugin-check: contract checks (no GoogleTest), allocation counting
install(TARGETS mint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT mint)
