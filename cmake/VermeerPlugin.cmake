# vermeer_add_plugin(<name> SOURCES <files...>)
#
# Builds one plugin as a shared library named <name>.so (no "lib" prefix:
# the file name is the plugin's name) into the plugin folder. The same
# helper is installed with the SDK for out-of-tree plugins.
function(vermeer_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vermeer::sdk)
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED VERMEER_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${VERMEER_PLUGIN_OUTPUT_DIR}")
  endif()
  if(COMMAND vermeer_warnings)
    vermeer_warnings(${name})
  endif()
  if(DEFINED VERMEER_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION "${VERMEER_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
