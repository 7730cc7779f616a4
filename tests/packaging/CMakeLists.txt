# Tests of packaging/ (the Debian packages, mint@.service). The packages come from their own build
# (scripts/package.sh: a second build of the tree, prefix /usr), so ctest only checks packages
# that are already there: configure with -DMINT_CHECK_PACKAGES_DIR=<dir with the .deb files>
# to get the test packaging.check_packages (lintian, unpacked run without environment, unit).
# Not in CI (.ci/run); scripts/package.sh runs the same script after building.
# Always (no package build needed): the maintainer scripts against a scratch root with stand-ins
# for adduser and systemd's tools, mint(1) from mint help, and the security review of the unit as
# configured (at most 3.0).
add_test(NAME packaging.maintainer_scripts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/maintainer_scripts.sh ${PROJECT_SOURCE_DIR}/packaging/debian)
add_test(NAME packaging.man_page
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/man_page.sh $<TARGET_FILE:mint> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/man)
add_test(NAME packaging.unit_security
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unit_security.sh ${PROJECT_BINARY_DIR}/packaging/mint@.service)

set(MINT_CHECK_PACKAGES_DIR "" CACHE PATH "Folder of mint_*.deb and mint-dev_*.deb for packaging.check_packages")
if(MINT_CHECK_PACKAGES_DIR)
  add_test(NAME packaging.check_packages
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_packages.sh ${MINT_CHECK_PACKAGES_DIR})
  set_tests_properties(packaging.check_packages PROPERTIES TIMEOUT 300 LABELS package)
endif()

# -DMINT_PACKAGE_TEST=ON: a test that builds the packages too (scripts/package.sh: a second build
# of the tree with prefix /usr, fast with ccache) and checks them. Too long for CI.
option(MINT_PACKAGE_TEST "ctest builds the Debian packages (scripts/package.sh) and checks them" OFF)
if(MINT_PACKAGE_TEST)
  add_test(NAME packaging.build_and_check
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/package.sh --out ${CMAKE_CURRENT_BINARY_DIR}/packages)
  set_tests_properties(packaging.build_and_check PROPERTIES TIMEOUT 3600 LABELS package)
endif()
