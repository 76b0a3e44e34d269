add_library(vawt_cli INTERFACE)
target_include_directories(vawt_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(vawt_cli INTERFACE CLI11::CLI11)

add_executable(vawt-modal vawt-modal/main.cpp)
target_link_libraries(vawt-modal PRIVATE vawt::drivers vawt_cli vawt::warnings)

add_executable(vawt-transient vawt-transient/main.cpp)
target_link_libraries(vawt-transient PRIVATE vawt::drivers vawt_cli vawt::warnings)

add_executable(vawt-optimize vawt-optimize/main.cpp)
target_link_libraries(vawt-optimize PRIVATE vawt::drivers vawt_cli vawt::warnings)

add_executable(vawt-cases vawt-cases/main.cpp)
target_link_libraries(vawt-cases PRIVATE vawt::drivers vawt_cli vawt::warnings)

# cmake --install build --prefix ~/.local puts the tools in ~/.local/bin (README "Install").
include(GNUInstallDirs)
install(TARGETS vawt-modal vawt-transient vawt-optimize vawt-cases RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
