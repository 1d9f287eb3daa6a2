# One Google Benchmark binary; every .cpp here is a benchmark file. `wetparticles reproduce`
# runs it and turns its JSON into the report's speed-against-error table.
find_package(benchmark REQUIRED)
file(GLOB WP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wp_bench ${WP_BENCH_SOURCES})
target_link_libraries(wp_bench PRIVATE wetparticles benchmark::benchmark_main GSL::gsl Ceres::ceres wp_warnings)
