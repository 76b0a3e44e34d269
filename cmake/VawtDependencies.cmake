# Every dependency comes from Debian's packages (scripts/setup installs them); nothing is
# downloaded at build time.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(spectra REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)

# SuiteSparse 5.x on Debian 12 ships no CMake package: find the libraries directly.
find_path(SUITESPARSE_INCLUDE_DIR NAMES umfpack.h cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_vawt_ss_libs umfpack cholmod klu btf amd colamd camd ccolamd suitesparseconfig)
set(SUITESPARSE_LIBRARIES "")
foreach(_lib IN LISTS _vawt_ss_libs)
  find_library(SUITESPARSE_${_lib}_LIBRARY NAMES ${_lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${_lib}_LIBRARY})
endforeach()
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
add_library(vawt_suitesparse INTERFACE)
add_library(vawt::suitesparse ALIAS vawt_suitesparse)
target_include_directories(vawt_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(vawt_suitesparse INTERFACE ${SUITESPARSE_LIBRARIES} ${LAPACK_LIBRARIES}
                                                 ${BLAS_LIBRARIES})

if(VAWT_ENABLE_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
add_library(vawt_openmp INTERFACE)
add_library(vawt::openmp ALIAS vawt_openmp)
if(VAWT_ENABLE_OPENMP)
  target_link_libraries(vawt_openmp INTERFACE OpenMP::OpenMP_CXX)
  target_compile_definitions(vawt_openmp INTERFACE VAWT_HAVE_OPENMP=1)
endif()

find_program(GNUPLOT_EXECUTABLE gnuplot)
