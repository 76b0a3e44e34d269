vawt_test(geometry verification SOURCES verification_geometry.cpp DEPS vawt::geometry)
vawt_test(geometry unit SOURCES unit_geometry.cpp DEPS vawt::geometry)
