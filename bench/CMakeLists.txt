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

add_executable(bench_plugin_call bench_plugin_call.cpp "${PROJECT_SOURCE_DIR}/plugins/primitive/sphere.cpp")
target_link_libraries(bench_plugin_call PRIVATE vermeer::kernel benchmark::benchmark)
target_compile_definitions(bench_plugin_call PRIVATE VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_plugin_call vermeer_plugins)
vermeer_warnings(bench_plugin_call)

# Meshes against bare Embree, and sphere-count scaling (kernel internals).
add_executable(bench_geometry bench_geometry.cpp)
target_link_libraries(bench_geometry PRIVATE vermeer::kernel embree)
target_include_directories(bench_geometry PRIVATE "${PROJECT_SOURCE_DIR}/kernel/src")
target_compile_definitions(bench_geometry PRIVATE VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_geometry vermeer_plugins)
vermeer_warnings(bench_geometry)

# The effect plan's own cost, and what leaving unused effects out saves (issue #9).
add_executable(bench_effect_plan bench_effect_plan.cpp)
target_link_libraries(bench_effect_plan PRIVATE vermeer::kernel benchmark::benchmark embree)
target_include_directories(bench_effect_plan PRIVATE "${PROJECT_SOURCE_DIR}/kernel/src")
target_compile_definitions(bench_effect_plan PRIVATE VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_effect_plan vermeer_plugins)
vermeer_warnings(bench_effect_plan)

# Parse time of scene files, against POV-Ray's in parse_vs_povray.sh.
add_executable(bench_parse_file parse_file.cpp)
target_link_libraries(bench_parse_file PRIVATE vermeer::lang vermeer::kernel)
add_dependencies(bench_parse_file vermeer_plugins)
vermeer_warnings(bench_parse_file)

# How the ways of sharing a frame's units between processes balance, on
# measured unit costs (docs/distributed.md).
add_executable(bench_cluster_balance cluster_balance.cpp)
target_link_libraries(bench_cluster_balance PRIVATE vermeer::lang vermeer::kernel)
add_dependencies(bench_cluster_balance vermeer_plugins)
vermeer_warnings(bench_cluster_balance)

# The per-message costs of the cluster queue, through the real MPI module
# (docs/distributed.md); only when the module is built.
if(VERMEER_WITH_MPI)
  add_executable(bench_cluster_message cluster_message.cpp)
  target_include_directories(bench_cluster_message PRIVATE "${PROJECT_SOURCE_DIR}/cli")
  target_compile_definitions(bench_cluster_message PRIVATE VERMEER_MPI_MODULE_PATH="$<TARGET_FILE:vermeer_mpi>")
  target_link_libraries(bench_cluster_message PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(bench_cluster_message vermeer_mpi)
  vermeer_warnings(bench_cluster_message)
endif()

# The render hot paths: film allocation, image writing, filtered shadows.
add_executable(bench_render_paths bench_render_paths.cpp)
target_link_libraries(bench_render_paths PRIVATE vermeer::kernel benchmark::benchmark)
target_compile_definitions(bench_render_paths PRIVATE VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench_render_paths vermeer_plugins)
vermeer_warnings(bench_render_paths)
