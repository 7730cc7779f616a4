# cmake -P script behind the test core.a_plugin_found_twice: a plugin found twice on the search
# path (here the build's leuze_odsl8 and a copy on --plugin-path) is said by `mint plugins`,
# `mint check` and `mint run`: which file is used (the first on the path) and which is not.
# Also `mint plugins --schema NAME`.   -DMINT=<mint> -DROOT=<src> -DPLUGIN=<built .so> -DWORK_DIR=<dir>
include("${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/copy")
file(COPY "${PLUGIN}" DESTINATION "${WORK_DIR}/copy")
get_filename_component(name "${PLUGIN}" NAME)
set(copy "${WORK_DIR}/copy/${name}")
set(used_and_not "sensor 'leuze_odsl8': using ${PLUGIN}; also found, not used: ${copy}")

mint(0 plugins --plugin-path "${WORK_DIR}/copy")
expect_in("${out}${err}" "used; also found, not used: ${copy}" "mint plugins")
expect_in("${out}${err}" "(not used)   leuze_odsl8" "mint plugins")
expect_in("${out}${err}" "not used: shadowed by ${PLUGIN} (the first on the search path is used)" "mint plugins")
mint(0 check configs/prototype_sim.yaml --plugin-path "${WORK_DIR}/copy" --dry-run-cycles 0)
expect_in("${out}${err}" "plugin:  found twice: ${used_and_not}" "mint check")
mint(0 run configs/prototype_sim.yaml --plugin-path "${WORK_DIR}/copy" --cycles 10 --out "${WORK_DIR}/run")
expect_in("${out}${err}" "${used_and_not}" "mint run")
# Without the copy: nothing said.
mint(0 check configs/prototype_sim.yaml --dry-run-cycles 0)
expect_not_in("${out}${err}" "found twice" "mint check without a copy")

# --schema NAME: that plugin's table only; an unknown name is an error.
mint(0 plugins --schema leuze_odsl8)
expect_in("${out}${err}" "### sensor `leuze_odsl8`" "plugins --schema leuze_odsl8")
expect_not_in("${out}${err}" "banner_q50" "plugins --schema leuze_odsl8")
mint(2 plugins --schema no_such_plugin)
expect_in("${out}${err}" "no plugin of that name" "plugins --schema no_such_plugin")
message(STATUS "core.a_plugin_found_twice: all steps passed")
