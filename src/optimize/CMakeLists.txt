vawt_module(optimize SOURCES problem.cpp search.cpp DEPS vawt::modal NLopt::nlopt nlohmann_json::nlohmann_json)
