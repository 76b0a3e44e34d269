vawt_test(optimize verification SOURCES verification_optimize.cpp DEPS vawt::drivers)
