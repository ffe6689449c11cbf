# The robustness suite (issue 8). CGAL is the exact referee and is used
# here only, in one translation unit (exact_referee.cpp), to keep the
# suite's compile time low.
find_package(CGAL CONFIG REQUIRED)

add_library(vermeer_exact_referee STATIC exact_referee.cpp)
target_link_libraries(vermeer_exact_referee PUBLIC vermeer::sdk PRIVATE CGAL::CGAL)
vermeer_warnings(vermeer_exact_referee)

vermeer_add_test(robustness_referee_test SOURCES referee_test.cpp LIBS vermeer_exact_referee vermeer::kernel)
target_include_directories(robustness_referee_test PRIVATE "${PROJECT_SOURCE_DIR}/kernel/src" "${PROJECT_SOURCE_DIR}/tests/kernel")
add_dependencies(robustness_referee_test vermeer_plugins)

# Whole renders, POV-Ray's beside ours for docs/robustness.md (no CGAL).
vermeer_add_test(robustness_render_test
  SOURCES watertight_image_test.cpp invariance_test.cpp edge_cases_test.cpp shadow_terminator_test.cpp
          primitive_invariance_test.cpp
  LIBS vermeer::kernel vermeer::lang vermeer_cli_lib)
target_include_directories(robustness_render_test PRIVATE "${PROJECT_SOURCE_DIR}/kernel/src" "${PROJECT_SOURCE_DIR}/tests/kernel")
target_compile_definitions(robustness_render_test PRIVATE VERMEER_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(robustness_render_test vermeer_plugins)
