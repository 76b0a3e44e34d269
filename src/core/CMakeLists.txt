vawt_module(core SOURCES error.cpp quadrature.cpp DEPS Eigen3::Eigen)
