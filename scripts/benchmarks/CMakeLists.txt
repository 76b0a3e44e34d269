# Benchmarks: built with -DVAWT_BUILD_BENCHMARKS=ON (preset "bench"), run by scripts/bench-*.
add_executable(bench_modal bench_modal.cpp)
target_link_libraries(bench_modal PRIVATE vawt::io vawt::modal vawt::warnings)
target_compile_definitions(bench_modal PRIVATE VAWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_wake bench_wake.cpp)
target_link_libraries(bench_wake PRIVATE vawt::drivers vawt::warnings)
target_compile_definitions(bench_wake PRIVATE VAWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_gradient bench_gradient.cpp)
target_link_libraries(bench_gradient PRIVATE vawt::drivers vawt::warnings)

add_executable(bench_tree bench_tree.cpp)
target_link_libraries(bench_tree PRIVATE vawt::drivers vawt::warnings)
target_compile_definitions(bench_tree PRIVATE VAWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
