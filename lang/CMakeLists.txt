# The scene language: POV-Ray 3.7 text to a scene description. Links only the
# header-only SDK (for the description's types and plugin declarations) and
# PEGTL; it knows nothing of rendering (DESIGN-NOTES 1).
add_library(vermeer_lang STATIC
  src/builtins.cpp
  src/callables.cpp
  src/splines.cpp
  src/deferred.cpp
  src/diagnostic.cpp
  src/evaluator.cpp
  src/expressions.cpp
  src/file_io.cpp
  src/function_compiler.cpp
  src/keywords.cpp
  src/load.cpp
  src/parser.cpp
  src/reference.cpp
  src/scene_builder.cpp
  src/scene_builder_atmosphere.cpp
  src/scene_builder_camera_light.cpp
  src/scene_builder_textures.cpp
  src/source_files.cpp
  src/token_conditionals.cpp
  src/transforms.cpp
  src/values.cpp)
add_library(vermeer::lang ALIAS vermeer_lang)
target_include_directories(vermeer_lang PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vermeer_lang PUBLIC vermeer::sdk PRIVATE taocpp::pegtl Threads::Threads)
vermeer_warnings(vermeer_lang)

# Prints docs/language.md from the keyword table and the built-in plugins.
add_executable(vermeer_language_reference tools/language_reference.cpp)
target_link_libraries(vermeer_language_reference PRIVATE vermeer::lang vermeer::kernel)
vermeer_warnings(vermeer_language_reference)
