# The command line, as a library (tested in tests/cli) and the executable.
add_library(vermeer_cli_lib STATIC
  povray_options.cpp
  pipeline.cpp
  animation.cpp
  render_state.cpp
  progress.cpp
  statistics.cpp
  error_report.cpp
  process.cpp
  geometry_queries.cpp
  compare/image_metrics.cpp
  compare/flip.cpp
  compare/compare_command.cpp
  compare/compare_report.cpp
  compare/corpus.cpp
  compare/povray_cache.cpp)
target_include_directories(vermeer_cli_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vermeer_cli_lib PUBLIC vermeer::kernel vermeer::lang nlohmann_json::nlohmann_json)
vermeer_warnings(vermeer_cli_lib)

add_executable(vermeer main.cpp)
target_link_libraries(vermeer PRIVATE vermeer_cli_lib CLI11::CLI11)
# The executable sits beside the plugins folder of the build tree, the
# first place it searches, so a build runs without installing.
set_target_properties(vermeer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_dependencies(vermeer vermeer_plugins)
vermeer_warnings(vermeer)
install(TARGETS vermeer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
