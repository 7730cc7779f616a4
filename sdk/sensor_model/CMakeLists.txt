# The datasheet model of a distance sensor (sdk/sensor_model/README.md), part of the SDK: a static
# library linked into each sensor plugin (in-tree banner_q50, leuze_odsl8, wenglor_cp08, and any
# out-of-tree one as mint::sensor_model), hidden inside the plugin like the plugin's own code.
add_library(mint_sensor_model STATIC
  src/datasheet_model.cpp
  src/datasheet_sensor.cpp
  src/fault_injection.cpp
)
add_library(mint::sensor_model ALIAS mint_sensor_model)
target_include_directories(mint_sensor_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mint_sensor_model PUBLIC mint_sdk PRIVATE $<BUILD_INTERFACE:mint_warnings>)
set_target_properties(mint_sensor_model PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN OFF
                                                   POSITION_INDEPENDENT_CODE ON EXPORT_NAME sensor_model)
