# The plugin loader's tests, with plugins built only for them.
#
# Test plugins go to folders of their own under this build directory, never
# to the real plugin folder (where `vermeer` would load them) and never to
# an install: each folder is one situation the loader must handle.
set(VERMEER_TEST_PLUGIN_ROOT "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
# What the kernel is compiled with (kernel/src/CMakeLists.txt), to check
# default_search_path against.
set(installed_plugin_dir "${CMAKE_INSTALL_PREFIX}/${VERMEER_PLUGIN_INSTALL_DIR}")
unset(VERMEER_PLUGIN_INSTALL_DIR)  # directory scope: the real plugins still install

set(test_plugin_sources "${CMAKE_CURRENT_SOURCE_DIR}/test_plugins")
set(test_plugin_targets "")

# vermeer_add_test_plugin(<name> <folder> <source> [definitions...])
# Builds <folder>/<name>.so; the target is prefixed so that it cannot clash
# with a real plugin's or another test's target name.
function(vermeer_add_test_plugin name folder source)
  set(target vermeer_test_plugin_${name})
  vermeer_add_plugin(${target} SOURCES "${test_plugin_sources}/${source}")
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY "${VERMEER_TEST_PLUGIN_ROOT}/${folder}")
  if(ARGN)
    target_compile_definitions(${target} PRIVATE ${ARGN})
  endif()
  set(test_plugin_targets ${test_plugin_targets} ${target} PARENT_SCOPE)
endfunction()

# good/: plugins that load; the tests create objects from them.
foreach(name test_ball test_cam test_lamp test_throw test_reject test_ignore)
  vermeer_add_test_plugin(${name} good ${name}.cpp)
endforeach()
# bad/: each refused on its own, loaded one file at a time.
vermeer_add_test_plugin(bad_abi bad bad_abi.cpp)
vermeer_add_test_plugin(no_entry bad no_entry.cpp)
foreach(defect null_keyword bad_keyword bad_kind bad_type positional_after_named duplicate_param
               required_after_optional fractional_int no_create no_destroy)
  string(TOUPPER "${defect}" defect_upper)
  vermeer_add_test_plugin(invalid_${defect} bad invalid.cpp INVALID_${defect_upper})
endforeach()
# crash/: a plugin that takes the process down while rendering.
vermeer_add_test_plugin(test_crash crash test_crash.cpp)
# duplicate/: two plugins claiming one keyword.
vermeer_add_test_plugin(dup_a duplicate duplicate.cpp)
vermeer_add_test_plugin(dup_b duplicate duplicate.cpp)

vermeer_add_test(test_plugin_registry
  SOURCES test_plugin_registry.cpp
  LIBS vermeer::kernel ${CMAKE_DL_LIBS} Threads::Threads)
vermeer_add_test(test_plugin_docs
  SOURCES test_plugin_docs.cpp
  LIBS vermeer::kernel)
foreach(test test_plugin_registry test_plugin_docs)
  add_dependencies(${test} ${test_plugin_targets})
  target_compile_definitions(${test} PRIVATE
    VERMEER_TEST_PLUGIN_DIR="${VERMEER_TEST_PLUGIN_ROOT}/good"
    VERMEER_TEST_BAD_PLUGIN_DIR="${VERMEER_TEST_PLUGIN_ROOT}/bad"
    VERMEER_TEST_DUPLICATE_PLUGIN_DIR="${VERMEER_TEST_PLUGIN_ROOT}/duplicate"
    VERMEER_TEST_INSTALL_PLUGIN_DIR="${installed_plugin_dir}"
    VERMEER_TEST_PLUGIN_DIR_FROM_BIN="${VERMEER_PLUGIN_DIR_FROM_BIN}")
endforeach()

# The same failures seen from the command line.
vermeer_add_test(test_plugin_failures SOURCES test_plugin_failures.cpp LIBS vermeer_cli_lib)
add_dependencies(test_plugin_failures vermeer ${test_plugin_targets})
target_compile_definitions(test_plugin_failures PRIVATE VERMEER_EXECUTABLE="$<TARGET_FILE:vermeer>"
  VERMEER_TEST_PLUGIN_DIR="${VERMEER_TEST_PLUGIN_ROOT}/good" VERMEER_TEST_CRASH_PLUGIN_DIR="${VERMEER_TEST_PLUGIN_ROOT}/crash")
