include(GoogleTest)

# vermeer_add_test(<name> SOURCES <files...> LIBS <targets...>)
# A GoogleTest executable registered with ctest test by test.
# Under the sanitizers (VERMEER_SANITIZE) everything runs several times
# slower: the corpus tests took over 600 s there on a loaded machine.
if(VERMEER_SANITIZE)
  set(VERMEER_TEST_TIMEOUT_SCALE 4)
else()
  set(VERMEER_TEST_TIMEOUT_SCALE 1)
endif()
math(EXPR vermeer_test_timeout "600 * ${VERMEER_TEST_TIMEOUT_SCALE}")

function(vermeer_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    VERMEER_PLUGIN_BUILD_DIR="${VERMEER_PLUGIN_OUTPUT_DIR}"
    VERMEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VERMEER_TEST_TIME_SCALE=${VERMEER_TEST_TIMEOUT_SCALE})
  vermeer_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${vermeer_test_timeout})
endfunction()

foreach(part lang kernel plugins cli reference sdk robustness corpus cluster)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
