vawt_module(app SOURCES modal_study.cpp DEPS vawt::io)
