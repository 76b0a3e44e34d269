vawt_test(coupling verification SOURCES verification_coupling.cpp DEPS vawt::coupling)
vawt_test(coupling regression SOURCES regression_thesis.cpp DEPS vawt::app LABELS slow
          TIMEOUT 900)
