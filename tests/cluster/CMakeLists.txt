# Rendering across processes with mpirun, on this one machine: only when
# the MPI module is built and Open MPI's mpirun is there.
find_program(VERMEER_MPIRUN NAMES mpirun)
if(VERMEER_WITH_MPI AND VERMEER_MPIRUN)
  vermeer_add_test(cluster_test SOURCES test_cluster.cpp LIBS vermeer_cli_lib)
  target_compile_definitions(cluster_test PRIVATE VERMEER_EXECUTABLE="$<TARGET_FILE:vermeer>"
    VERMEER_MPIRUN="${VERMEER_MPIRUN}")
  add_dependencies(cluster_test vermeer)
endif()
