# Compiler options and warnings as interface targets (cpp-best-practices style): every vawt
# target links vawt::options and vawt::warnings instead of setting flags globally.
add_library(vawt_options INTERFACE)
add_library(vawt::options ALIAS vawt_options)
add_library(vawt_warnings INTERFACE)
add_library(vawt::warnings ALIAS vawt_warnings)

target_compile_features(vawt_options INTERFACE cxx_std_17)
# vawt parallelizes at the level of its own loops (rotor speeds, wake nodes); nested OpenMP inside
# Eigen's small GEMMs only adds thread overhead.
target_compile_definitions(vawt_options INTERFACE EIGEN_DONT_PARALLELIZE)

target_compile_options(vawt_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wconversion -Wsign-conversion
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(VAWT_WARNINGS_AS_ERRORS)
  target_compile_options(vawt_warnings INTERFACE -Werror)
endif()

if(VAWT_ENABLE_SANITIZERS)
  target_compile_options(vawt_options INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(vawt_options INTERFACE -fsanitize=address,undefined)
endif()
