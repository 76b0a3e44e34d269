vawt_module(coupling SOURCES kinematics.cpp aeroelastic.cpp DEPS vawt::aero vawt::beam)
