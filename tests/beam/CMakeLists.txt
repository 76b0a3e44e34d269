vawt_test(beam unit SOURCES unit_beam.cpp DEPS vawt::beam)
vawt_test(beam verification SOURCES verification_static.cpp verification_newmark.cpp
          verification_sections.cpp verification_gravity.cpp verification_derivative.cpp
          DEPS vawt::beam vawt::modal vawt::section)
