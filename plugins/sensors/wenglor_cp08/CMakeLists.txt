mint_add_plugin(wenglor_cp08 KIND sensor SOURCES wenglor_cp08.cpp LIBRARIES mint::sensor_model)
