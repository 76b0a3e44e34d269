vawt_module(section SOURCES properties.cpp thin_walled.cpp DEPS vawt::core Eigen3::Eigen)
