# The paper's experiment outside the running loop: pattern files, metrics, plots (gnuplot),
# report, error budget, comparisons. Linked by the package's commands (tools/) and the tests.
file(GLOB experiment_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB experiment_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.gp")

# The gnuplot scripts are compiled in, so an installed `mint` needs no data directory; they are
# written next to each run's plots, where they can be edited and re-run by hand.
set(embedded "${CMAKE_CURRENT_BINARY_DIR}/embedded_scripts.cpp")
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DSCRIPT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/scripts
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_scripts.cmake"
  DEPENDS ${experiment_scripts} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_scripts.cmake"
  COMMENT "Embedding gnuplot scripts")

add_library(mint_experiment STATIC ${experiment_sources} "${embedded}")
add_library(mint::experiment ALIAS mint_experiment)
target_include_directories(mint_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mint_experiment PUBLIC mint::sdk PRIVATE yaml-cpp mint_warnings)
