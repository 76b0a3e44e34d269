vawt_test(io unit SOURCES unit_config.cpp unit_stations.cpp DEPS vawt::io vawt::beam)
