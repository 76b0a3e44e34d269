find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
vawt_module(app SOURCES modal_study.cpp rigid_study.cpp aeroelastic_study.cpp optimize_study.cpp
            progress.cpp
            DEPS vawt::io vawt::coupling vawt::optimize ${FFTW3_LIBRARY})
target_include_directories(vawt_app SYSTEM PRIVATE ${FFTW3_INCLUDE_DIR})
