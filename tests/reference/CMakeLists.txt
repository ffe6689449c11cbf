vermeer_add_test(reference_test SOURCES test_reference.cpp LIBS vermeer_cli_lib)
target_compile_definitions(reference_test PRIVATE
  VERMEER_EXECUTABLE="$<TARGET_FILE:vermeer>"
  VERMEER_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/test-artifacts")
add_dependencies(reference_test vermeer)
