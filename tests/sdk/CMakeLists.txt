# The installed SDK builds an out-of-tree plugin that then renders.
add_test(NAME sdk_install_and_out_of_tree_plugin
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_plugin.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(sdk_install_and_out_of_tree_plugin PROPERTIES TIMEOUT ${vermeer_test_timeout})
