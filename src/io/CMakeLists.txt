vawt_module(io SOURCES yaml_reader.cpp config.cpp output.cpp
            DEPS vawt::modal vawt::aero yaml-cpp nlohmann_json::nlohmann_json)
