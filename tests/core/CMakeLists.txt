vawt_test(core unit SOURCES unit_core.cpp DEPS vawt::core)
