# The runtime: loader, configuration, scheduler, cycle, recorder. Static, linked into the `mint`
# command and the tests; plugins never link it (they see only the SDK).
file(GLOB core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(mint_core STATIC ${core_sources})
target_include_directories(mint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mint_core PUBLIC mint::sdk yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt Boost::headers Threads::Threads ${CMAKE_DL_LIBS} PRIVATE mint_warnings)
set(MINT_SITE_PLUGIN_DIR "/usr/local/lib/mint/plugins" CACHE PATH
    "Folder of out-of-tree plugins every mint searches last (a packaged mint in /usr finds plugins installed with the default prefix)")
target_compile_definitions(mint_core PRIVATE MINT_SITE_PLUGIN_DIR="${MINT_SITE_PLUGIN_DIR}")
# PRIVATE (only loader.cpp uses it): a public definition naming this build's folder or install
# layout would make every file that includes the core differ between worktrees and the package
# build (no compiler cache hit); the tests get the build's plugin folder from mint_add_test.
target_compile_definitions(mint_core PRIVATE MINT_PLUGIN_RELATIVE_DIR="../${MINT_PLUGIN_INSTALL_DIR}")

