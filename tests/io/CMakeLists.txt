vawt_test(io unit SOURCES unit_config.cpp DEPS vawt::io)
