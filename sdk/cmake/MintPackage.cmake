# Install rules of the SDK and the CMake package (find_package(mint)). Included from
# sdk/CMakeLists.txt after the targets exist. Components: mint (the command and libmint_sdk's
# shared library, which it links), plugins, tools, data and service (packaging/CMakeLists.txt),
# sdk (headers, the library's namelink, the CMake package); `cmake --install build` without
# --component installs them all. The Debian packages: mint = all but sdk, mint-dev = sdk.
include(CMakePackageConfigHelpers)

# The SemVer in sdk/include/mint/sdk/version.hpp is the project's version: one number to bump.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../include/mint/sdk/version.hpp" mint_version_line
     REGEX "^#define MINT_SDK_VERSION_STRING ")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" mint_header_version "${mint_version_line}")
if(NOT mint_header_version STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "sdk/include/mint/sdk/version.hpp says ${mint_header_version}, the project says "
                      "${PROJECT_VERSION}: bump both (CHANGELOG.md)")
endif()
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../include/mint/sdk/version.hpp" mint_abi_line
     REGEX "kAbiVersion = [0-9]+;")
# (file(STRINGS) keeps the line's ';' escaped as '\;': match the number only.)
string(REGEX REPLACE "^.*kAbiVersion = ([0-9]+).*$" "\\1" MINT_ABI_VERSION "${mint_abi_line}")
if(NOT MINT_ABI_VERSION MATCHES "^[0-9]+$")
  message(FATAL_ERROR "cannot read kAbiVersion from sdk/include/mint/sdk/version.hpp (got '${MINT_ABI_VERSION}')")
endif()

set_target_properties(mint_sdk PROPERTIES EXPORT_NAME sdk)
set_target_properties(mint_testkit PROPERTIES EXPORT_NAME testkit)
install(TARGETS mint_sdk mint_testkit mint_sensor_model mint_alloc_counter EXPORT mintTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT mint NAMELINK_COMPONENT sdk
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/../include/" "${CMAKE_CURRENT_LIST_DIR}/../testkit/include/"
                  "${CMAKE_CURRENT_LIST_DIR}/../sensor_model/include/"
                  "${CMAKE_CURRENT_LIST_DIR}/../testkit/alloc_counter/include/"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mint" COMPONENT sdk)
# The example plugins (a sensor on the datasheet model, a module, a command), to copy and build
# against this install: share/mint/examples (docs/writing-a-plugin.md).
install(DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/../examples/" DESTINATION "${CMAKE_INSTALL_DATADIR}/mint/examples"
        COMPONENT sdk)

set(MINT_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/mint")
install(EXPORT mintTargets NAMESPACE mint:: DESTINATION "${MINT_CMAKE_INSTALL_DIR}" COMPONENT sdk)
configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/mintConfig.cmake.in"
                              "${CMAKE_CURRENT_BINARY_DIR}/mintConfig.cmake"
                              INSTALL_DESTINATION "${MINT_CMAKE_INSTALL_DIR}"
                              PATH_VARS CMAKE_INSTALL_BINDIR MINT_PLUGIN_INSTALL_DIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/mintConfigVersion.cmake"
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mintConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/mintConfigVersion.cmake"
              "${CMAKE_CURRENT_LIST_DIR}/MintPlugin.cmake"
        DESTINATION "${MINT_CMAKE_INSTALL_DIR}" COMPONENT sdk)
