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
  cluster/cluster.cpp
  cluster/frame_sharing.cpp
  cluster/unit_collector.cpp
  compare/image_metrics.cpp
  compare/flip.cpp
  compare/compare_command.cpp
  compare/compare_report.cpp
  compare/corpus.cpp
  compare/povray_cache.cpp
  sweep/bitmap_font.cpp
  sweep/sweep_parameter.cpp
  sweep/sweep_measure.cpp
  sweep/sweep_plot.cpp
  sweep/sweep_report.cpp
  sweep/povray_sweep.cpp
  sweep/sweep_command.cpp)
target_include_directories(vermeer_cli_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vermeer_cli_lib PRIVATE ${CMAKE_DL_LIBS})

# Rendering across machines (mpirun): the MPI module, the only code that
# links Open MPI, loaded at run time by cluster/cluster.cpp - so `vermeer`
# itself does not depend on MPI. Built when Open MPI is found.
option(VERMEER_MPI "Build the MPI module when Open MPI is found" ON)
if(VERMEER_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX QUIET)
endif()
set(vermeer_with_mpi OFF)
if(VERMEER_MPI AND MPI_CXX_FOUND)
  set(vermeer_with_mpi ON)
  add_library(vermeer_mpi MODULE cluster/mpi_module.cpp)
  target_link_libraries(vermeer_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(vermeer_mpi PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
  vermeer_warnings(vermeer_mpi)
  install(TARGETS vermeer_mpi LIBRARY DESTINATION "${VERMEER_IMAGE_IO_INSTALL_DIR}")
  set(vermeer_mpi_build_path "$<TARGET_FILE:vermeer_mpi>")
  message(STATUS "MPI module: on (Open MPI ${MPI_CXX_VERSION})")
else()
  set(vermeer_mpi_build_path "")
  message(STATUS "MPI module: off (Open MPI not found)")
endif()
set(VERMEER_WITH_MPI ${vermeer_with_mpi} PARENT_SCOPE)  # tests/cluster runs only with it
target_compile_definitions(vermeer_cli_lib PRIVATE VERMEER_MPI_FROM_BIN="${VERMEER_MPI_FROM_BIN}"
  VERMEER_MPI_BUILD_PATH="${vermeer_mpi_build_path}")
target_link_libraries(vermeer_cli_lib PUBLIC vermeer::kernel vermeer::lang nlohmann_json::nlohmann_json)
vermeer_warnings(vermeer_cli_lib)

add_executable(vermeer main.cpp)
target_link_libraries(vermeer PRIVATE vermeer_cli_lib CLI11::CLI11)
# The executable sits beside the plugins folder of the build tree, the
# first place it searches, so a build runs without installing.
set_target_properties(vermeer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_dependencies(vermeer vermeer_plugins)
if(vermeer_with_mpi)
  add_dependencies(vermeer vermeer_mpi)
endif()
vermeer_warnings(vermeer)
install(TARGETS vermeer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
