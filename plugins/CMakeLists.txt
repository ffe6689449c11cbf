# One plugin per file: plugins/<kind>/<name>.cpp becomes <name>.so.
file(GLOB VERMEER_PLUGIN_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/primitive/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/camera/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/light/*.cpp")
set(VERMEER_PLUGIN_TARGETS "")
foreach(source IN LISTS VERMEER_PLUGIN_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  vermeer_add_plugin(${name} SOURCES "${source}")
  list(APPEND VERMEER_PLUGIN_TARGETS ${name})
endforeach()
# Everything that renders depends on the plugins being built.
add_custom_target(vermeer_plugins DEPENDS ${VERMEER_PLUGIN_TARGETS})
# Meshes are built through OpenMesh (Debian libopenmesh-dev).
target_link_libraries(mesh2 PRIVATE OpenMeshCore)
target_link_libraries(mesh PRIVATE OpenMeshCore)
target_link_libraries(bicubic_patch PRIVATE OpenMeshCore)
# Text outlines are read with FreeType (Debian libfreetype-dev).
find_package(Freetype REQUIRED)
target_link_libraries(text PRIVATE Freetype::Freetype)
