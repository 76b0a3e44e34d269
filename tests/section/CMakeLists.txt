vawt_test(section verification SOURCES verification_thin_walled.cpp DEPS vawt::section)
vawt_test(section unit SOURCES unit_section.cpp DEPS vawt::section)
