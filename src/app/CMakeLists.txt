vawt_module(app SOURCES modal_study.cpp rigid_study.cpp progress.cpp DEPS vawt::io)
