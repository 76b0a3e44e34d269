vawt_test(drivers unit SOURCES unit_drivers.cpp DEPS vawt::drivers)
