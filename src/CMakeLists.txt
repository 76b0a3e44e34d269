# One library per physics module (STYLE.md). Dependencies point one way:
#   core <- geometry <- section <- beam <- modal
#   core <- aero (geometry)            coupling sees beam and aero
#   io builds every module's Params from a config
function(vawt_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(vawt_${name} ${ARG_SOURCES})
  add_library(vawt::${name} ALIAS vawt_${name})
  target_include_directories(vawt_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(vawt_${name} PUBLIC vawt::options ${ARG_DEPS} PRIVATE vawt::warnings)
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(section)
add_subdirectory(beam)
add_subdirectory(modal)
add_subdirectory(aero)
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(optimize)
add_subdirectory(post)
add_subdirectory(drivers)
