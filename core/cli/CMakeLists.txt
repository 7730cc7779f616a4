# mint_cli: what the `mint` program and the extension programs of plugin packages share (exit
# codes, CONFIG/--set/--plugin-path, durations, loading a runtime with located errors, the
# end-of-run report, stop signals, the extension entry point). Names no module.
add_library(mint_cli STATIC src/options.cpp src/session.cpp src/run_output.cpp src/extension.cpp src/run_dir.cpp)
add_library(mint::cli ALIAS mint_cli)
target_include_directories(mint_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mint_cli PUBLIC mint_core CLI11::CLI11 PRIVATE fmt::fmt mint_warnings)
