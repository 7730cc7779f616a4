# What an installed mint brings besides the programs and libraries (configurations and patterns
# in <datadir>/mint, the documents, the systemd unit mint@.service), and the Debian packages made
# from the same install rules (`cpack -G DEB`, scripts/package.sh, docs/deployment.md):
#   mint_<version>_amd64.deb      components mint, plugins, tools, data, service
#   mint-dev_<version>_amd64.deb  component sdk (headers, CMake package, test kits)
set(MINT_DATA_DIR "${CMAKE_INSTALL_DATADIR}/mint")
set(MINT_DOC_DIR "${CMAKE_INSTALL_FULL_DATADIR}/doc/mint")
set(MINT_SYSTEMD_UNIT_DIR "lib/systemd/system" CACHE STRING
    "Where mint@.service is installed, relative to the prefix (/usr: /usr/lib/systemd/system)")

install(DIRECTORY "${PROJECT_SOURCE_DIR}/configs/" DESTINATION "${MINT_DATA_DIR}/configs" COMPONENT data)
install(FILES "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mint" COMPONENT data)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mint/docs" COMPONENT data)
# The READMEs the documents point to, at their repository paths (docs/rsi.md names
# plugins/robots/kuka_rsi/README.md and its rsi_sim/README.md).
foreach(readme plugins/robots/kuka_rsi plugins/robots/kuka_rsi/rsi_sim)
  install(FILES "${PROJECT_SOURCE_DIR}/${readme}/README.md" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mint/${readme}"
          COMPONENT data)
endforeach()

# mint(1), made from `mint help` at install time (then every command of the packages is built),
# gzipped as Debian wants it.
install(CODE "
  execute_process(COMMAND \"${CMAKE_COMMAND}\" -DMINT=$<TARGET_FILE:mint> -DVERSION=${PROJECT_VERSION}
                          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mint.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR \"mint.1: the man page could not be made from mint help\")
  endif()
  execute_process(COMMAND gzip -9nf ${CMAKE_CURRENT_BINARY_DIR}/mint.1)
  file(INSTALL ${CMAKE_CURRENT_BINARY_DIR}/mint.1.gz
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_MANDIR}/man1\")
" COMPONENT mint)

configure_file(systemd/mint@.service.in "${CMAKE_CURRENT_BINARY_DIR}/mint@.service" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mint@.service" DESTINATION "${MINT_SYSTEMD_UNIT_DIR}" COMPONENT service)

# --- Debian packages ---------------------------------------------------------------------------
# Debian wants a copyright file and a compressed changelog in each package's doc folder (a native
# package: changelog.gz).
# The Maintainer field and the changelog's signature: who builds the packages, from the build's
# configuration (-DMINT_PACKAGE_CONTACT="Name <email>"; else Debian's DEBFULLNAME and DEBEMAIL;
# else git's user.name and user.email). scripts/package.sh refuses to build without one.
set(MINT_PACKAGE_CONTACT "" CACHE STRING "Maintainer of the Debian packages: Name <email> (default: DEBFULLNAME <DEBEMAIL>, or git's user)")
set(MINT_PACKAGE_MAINTAINER "${MINT_PACKAGE_CONTACT}")
if(NOT MINT_PACKAGE_MAINTAINER AND DEFINED ENV{DEBFULLNAME} AND DEFINED ENV{DEBEMAIL})
  set(MINT_PACKAGE_MAINTAINER "$ENV{DEBFULLNAME} <$ENV{DEBEMAIL}>")
endif()
if(NOT MINT_PACKAGE_MAINTAINER)
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" config user.name OUTPUT_VARIABLE git_name
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" config user.email OUTPUT_VARIABLE git_email
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(git_name AND git_email)
      set(MINT_PACKAGE_MAINTAINER "${git_name} <${git_email}>")
    endif()
  endif()
endif()
if(NOT MINT_PACKAGE_MAINTAINER)
  set(MINT_PACKAGE_MAINTAINER "unknown <unknown@invalid>")  # scripts/package.sh stops on it
endif()
string(TIMESTAMP MINT_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(debian/changelog.in "${CMAKE_CURRENT_BINARY_DIR}/changelog" @ONLY)
find_program(GZIP_PROGRAM gzip)
if(GZIP_PROGRAM)
  foreach(pkg mint mint-dev)
    set(out "${CMAKE_CURRENT_BINARY_DIR}/${pkg}/changelog.gz")
    file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/${pkg}")
    execute_process(COMMAND ${GZIP_PROGRAM} -9nc "${CMAKE_CURRENT_BINARY_DIR}/changelog" OUTPUT_FILE "${out}")
  endforeach()
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mint/changelog.gz" debian/copyright
          DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mint" COMPONENT data)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/mint-dev/changelog.gz" debian/copyright
          DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/mint-dev" COMPONENT sdk)
endif()

set(CPACK_PACKAGE_NAME mint)
set(CPACK_PACKAGE_VENDOR "the mint authors")
set(CPACK_PACKAGE_CONTACT "${MINT_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
set(CPACK_COMPONENTS_ALL mint plugins tools data service sdk)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME mint)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME mint-dev)
# CPack writes the synopsis (CPACK_PACKAGE_DESCRIPTION_SUMMARY), then these lines, indented.
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "mint closes the loop between an industrial robot (KUKA over RSI) and the
measuring modules on its end-effector: the mint command, its plugins and
their commands, configurations and patterns under /usr/share/mint, the
systemd unit mint@.service and the documents.")
set(CPACK_DEBIAN_DEV_DESCRIPTION "The SDK of mint: headers, CMake package (find_package(mint)) and contract
test kits to build mint plugins and commands out of tree.")
# libmint_sdk is a public shared library in /usr/lib: ldconfig runs from a trigger. The
# maintainer scripts create the service's user and follow the instances of mint@.service
# (deb-systemd-invoke: stopped on remove, restarted on upgrade when they ran; no dangling link
# after purge).
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/triggers" "activate-noawait ldconfig\n")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_BINARY_DIR}/triggers"
    "${CMAKE_CURRENT_SOURCE_DIR}/debian/postinst" "${CMAKE_CURRENT_SOURCE_DIR}/debian/prerm"
    "${CMAKE_CURRENT_SOURCE_DIR}/debian/postrm")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Besides the libraries (shlibdeps): adduser for the user, init-system-helpers for
# deb-systemd-invoke and deb-systemd-helper.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "adduser, init-system-helpers (>= 1.54)")
# The SDK's headers use Eigen and spdlog (mintConfig.cmake finds them); the test kits GoogleTest.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "mint (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), libspdlog-dev, libfmt-dev, cmake (>= 3.25)")
set(CPACK_DEBIAN_DEV_PACKAGE_SUGGESTS "libgtest-dev")

# After include(CPack): the component functions append to the CPack configuration it wrote.
include(CPack)
cpack_add_component_group(runtime)
cpack_add_component_group(dev)
foreach(component mint plugins tools data service)
  cpack_add_component(${component} GROUP runtime)
endforeach()
cpack_add_component(sdk GROUP dev)
