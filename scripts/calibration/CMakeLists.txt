add_executable(calibrate_17m calibrate_17m.cpp)
target_link_libraries(calibrate_17m PRIVATE vawt::io vawt::modal vawt::warnings)
