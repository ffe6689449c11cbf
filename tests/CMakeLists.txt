include(GoogleTest)

# vermeer_add_test(<name> SOURCES <files...> LIBS <targets...>)
# A GoogleTest executable registered with ctest test by test.
function(vermeer_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}"
    VERMEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vermeer_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(part lang kernel plugins cli reference sdk robustness corpus cluster)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
