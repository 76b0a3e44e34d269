vawt_test(coupling verification SOURCES verification_coupling.cpp DEPS vawt::coupling vawt::drivers)
vawt_test(coupling regression SOURCES regression_thesis.cpp DEPS vawt::drivers vawt::modal LABELS slow
          TIMEOUT 900)
