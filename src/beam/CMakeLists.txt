vawt_module(beam SOURCES beam_model.cpp saddle_solver.cpp mixed_system.cpp newmark.cpp DEPS vawt::geometry vawt::section vawt::suitesparse)
