# Benchmarks: Google Benchmark micro-benchmarks here; whole-render timings
# against POV-Ray in render_vs_povray.sh. Never run as tests.
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE vermeer::kernel benchmark::benchmark)
target_compile_definitions(bench_kernel PRIVATE VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_kernel vermeer_plugins)
vermeer_warnings(bench_kernel)

add_executable(bench_parse bench_parse.cpp)
target_link_libraries(bench_parse PRIVATE vermeer::lang benchmark::benchmark)
vermeer_warnings(bench_parse)

# Parse time of scene files, against POV-Ray's in parse_vs_povray.sh.
add_executable(bench_parse_file parse_file.cpp)
target_link_libraries(bench_parse_file PRIVATE vermeer::lang)
vermeer_warnings(bench_parse_file)
