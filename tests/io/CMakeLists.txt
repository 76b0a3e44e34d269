vawt_test(io unit SOURCES unit_config.cpp unit_stations.cpp unit_limits.cpp unit_config_fuzz.cpp
          unit_wind_shear.cpp DEPS vawt::io vawt::beam)
