# Plugins for the loader tests, good and deliberately broken. They go to a test-only directory
# (never the real plugin directory) and are never installed.
set(MINT_TEST_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/plugins" CACHE INTERNAL "loader test plugins")
set(MINT_TEST_PLUGIN_TARGETS "" CACHE INTERNAL "loader test plugin targets")

function(mint_test_plugin file_stem source)
  set(target mint_test_plugin_${file_stem})
  add_library(${target} MODULE ${source})
  target_link_libraries(${target} PRIVATE mint::sdk mint_warnings)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME "${file_stem}"
                                             LIBRARY_OUTPUT_DIRECTORY "${MINT_TEST_PLUGIN_DIR}"
                                             CXX_VISIBILITY_PRESET hidden)
  set(MINT_TEST_PLUGIN_TARGETS ${MINT_TEST_PLUGIN_TARGETS} ${target} CACHE INTERNAL "")
endfunction()

mint_test_plugin(mint_sensor_good good.cpp)
mint_test_plugin(mint_sensor_throwing throwing.cpp)
mint_test_plugin(mint_sensor_throws_plainly throws_plainly.cpp)
mint_test_plugin(mint_sensor_wrong_abi wrong_abi.cpp)
mint_test_plugin(mint_sensor_wrong_size wrong_size.cpp)
mint_test_plugin(mint_sensor_wrong_kind wrong_kind.cpp)
mint_test_plugin(mint_sensor_no_symbol no_symbol.cpp)
mint_test_plugin(mint_sensor_other_build other_build.cpp)
mint_test_plugin(mint_sensor_unresolved unresolved.cpp)
# The other std::string: its SDK calls resolve to symbols libmint_sdk does not define.
mint_test_plugin(mint_sensor_old_string_abi old_string_abi.cpp)
target_compile_definitions(mint_test_plugin_mint_sensor_old_string_abi PRIVATE _GLIBCXX_USE_CXX11_ABI=0)
mint_test_plugin(mint_sensor_misnamed misnamed.cpp)
mint_test_plugin(mint_filter_pass pass_filter.cpp)

# Not a shared library at all: dlopen must fail with its own words.
file(WRITE "${MINT_TEST_PLUGIN_DIR}/mint_sensor_not_elf.so"
     "This text file is named like a plugin but is not an ELF shared library; the loader must say so.\n")
