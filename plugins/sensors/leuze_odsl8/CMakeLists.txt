mint_add_plugin(leuze_odsl8 KIND sensor SOURCES leuze_odsl8.cpp LIBRARIES mint::sensor_model)
