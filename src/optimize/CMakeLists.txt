vawt_module(optimize SOURCES problem.cpp search.cpp DEPS vawt::io NLopt::nlopt yaml-cpp)
