# The SDK: public headers and libmint_sdk (shared, one copy for the host and every plugin).
add_library(mint_sdk SHARED
  src/params.cpp
  src/error_place.cpp
  src/names.cpp
  src/channels.cpp
  src/plugin.cpp
  src/sources.cpp
  src/csv.cpp
  src/run_directory.cpp
  src/step_limit.cpp
  src/transport/modbus_tcp_source.cpp
  src/transport/serial_source.cpp
)
add_library(mint::sdk ALIAS mint_sdk)
target_include_directories(mint_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# libmodbus (Debian libmodbus-dev) for source: modbus_tcp; private: plugins never see it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus>=3.1)
target_link_libraries(mint_sdk PUBLIC Eigen3::Eigen spdlog::spdlog
                               PRIVATE yaml-cpp mint_warnings PkgConfig::MODBUS Threads::Threads)
target_compile_definitions(mint_sdk PUBLIC BOOST_DLL_USE_STD_FS)
set_target_properties(mint_sdk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# Contract test kits: header-only GoogleTest helpers any plugin's tests can call.
add_library(mint_testkit INTERFACE)
add_library(mint::testkit ALIAS mint_testkit)
target_include_directories(mint_testkit INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/testkit/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mint_testkit INTERFACE mint_sdk)

# Counts heap allocations per thread (replaces the global operator new/delete), for the kits'
# "does not allocate" checks: linked by the mint program (`mint plugin-check`, also for the
# plugins it dlopens), by the tests that prove cycle code does not allocate, and by a plugin's
# own contract test (mint::alloc_counter, then opt.allocations = testkit::alloc_counter_probe()).
# Static, so only programs that link it get the replacement.
add_library(mint_alloc_counter STATIC testkit/alloc_counter/alloc_counter.cpp)
add_library(mint::alloc_counter ALIAS mint_alloc_counter)
target_include_directories(mint_alloc_counter PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/testkit/alloc_counter/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mint_alloc_counter PRIVATE $<BUILD_INTERFACE:mint_warnings>)
set_target_properties(mint_alloc_counter PROPERTIES EXPORT_NAME alloc_counter)

# The datasheet model of a distance sensor (mint::sensor_model), for sensor plugins.
add_subdirectory(sensor_model)
# The SDK's tools: the Modbus TCP test server (`mint modbus-plane-server`).
add_subdirectory(tools/modbus_test_server)

# Install: libmint_sdk, the SDK and test-kit headers, and the CMake package for plugin authors.
include(cmake/MintPackage.cmake)
