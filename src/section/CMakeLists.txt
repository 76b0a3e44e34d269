vawt_module(section SOURCES properties.cpp thin_walled.cpp spec.cpp DEPS vawt::core Eigen3::Eigen)
