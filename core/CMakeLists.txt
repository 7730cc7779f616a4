# The runtime: loader, configuration, scheduler, cycle, recorder. Static, linked into the `mint`
# command and the tests; plugins never link it (they see only the SDK).
file(GLOB core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# The live view (docs/live.md): cpp-httplib (Debian libcpp-httplib-dev, a compiled library whose
# pkg-config flags must be used as they are: they change its classes) and the dashboard's page
# with Chart.js (Debian libjs-chart.js), embedded at build time by core/web/embed_assets.cmake.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_file(MINT_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH)
if(NOT MINT_CHARTJS)
  message(FATAL_ERROR "Chart.js not found in /usr/share/javascript/chart.js: apt-get install libjs-chart.js "
                      "(scripts/install-deps.sh), or set MINT_CHARTJS to chart.min.js")
endif()
set(web_dir "${CMAKE_CURRENT_SOURCE_DIR}/web")
set(web_assets "/index.html>${web_dir}/index.html>text/html, charset=utf-8"
               "/app.js>${web_dir}/app.js>text/javascript, charset=utf-8"
               "/style.css>${web_dir}/style.css>text/css, charset=utf-8"
               "/chart.js>${MINT_CHARTJS}>text/javascript, charset=utf-8")
string(REPLACE ";" "|" web_assets_arg "${web_assets}")
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp"
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${web_assets_arg}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
          -P "${web_dir}/embed_assets.cmake"
  DEPENDS "${web_dir}/index.html" "${web_dir}/app.js" "${web_dir}/style.css" "${MINT_CHARTJS}"
          "${web_dir}/embed_assets.cmake"
  COMMENT "Embedding the live view's page (core/web, Chart.js)"
  VERBATIM)
add_library(mint_core STATIC ${core_sources} "${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp")
target_include_directories(mint_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mint_core PRIVATE PkgConfig::CPP_HTTPLIB)
target_include_directories(mint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mint_core PUBLIC mint::sdk yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt Boost::headers Threads::Threads ${CMAKE_DL_LIBS} PRIVATE mint_warnings)
set(MINT_SITE_PLUGIN_DIR "/usr/local/lib/mint/plugins" CACHE PATH
    "Folder of out-of-tree plugins every mint searches last (a packaged mint in /usr finds plugins installed with the default prefix)")
target_compile_definitions(mint_core PRIVATE MINT_SITE_PLUGIN_DIR="${MINT_SITE_PLUGIN_DIR}")
# PRIVATE (only loader.cpp uses it): a public definition naming this build's folder or install
# layout would make every file that includes the core differ between worktrees and the package
# build (no compiler cache hit); the tests get the build's plugin folder from mint_add_test.
target_compile_definitions(mint_core PRIVATE MINT_PLUGIN_RELATIVE_DIR="../${MINT_PLUGIN_INSTALL_DIR}")

