mint_add_plugin(banner_q50 KIND sensor SOURCES banner_q50.cpp LIBRARIES mint::sensor_model)
