find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
vawt_module(post SOURCES spectrum.cpp revolutions.cpp fatigue.cpp DEPS vawt::core ${FFTW3_LIBRARY})
target_include_directories(vawt_post SYSTEM PRIVATE ${FFTW3_INCLUDE_DIR})
