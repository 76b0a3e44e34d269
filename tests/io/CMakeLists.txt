vawt_test(io unit SOURCES unit_config.cpp unit_wind_shear.cpp DEPS vawt::io)
