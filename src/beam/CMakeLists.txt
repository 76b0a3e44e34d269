vawt_module(beam SOURCES beam_model.cpp saddle_solver.cpp DEPS vawt::geometry vawt::section vawt::suitesparse)
