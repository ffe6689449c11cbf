vermeer_add_test(vermeer_lang_tests
  SOURCES grammar_test.cpp evaluator_test.cpp scene_test.cpp errors_test.cpp appearance_scene_test.cpp csg_scene_test.cpp values_test.cpp
    pigment_scene_test.cpp token_conditional_test.cpp plugin_syntax_test.cpp texture_scene_test.cpp
    motion_scene_test.cpp glossy_scene_test.cpp camera_normal_scene_test.cpp
  LIBS vermeer::lang taocpp::pegtl)
target_include_directories(vermeer_lang_tests PRIVATE ${PROJECT_SOURCE_DIR}/lang/src)

# The corpus: POV-Ray's include files and example scenes (Debian's
# povray-includes and povray-examples), with the real plugins' declarations.
vermeer_add_test(vermeer_lang_corpus_tests
  SOURCES corpus_test.cpp reference_test.cpp parse_time_noise_test.cpp internal_functions_test.cpp
  LIBS vermeer::lang vermeer::kernel vermeer_cli_lib)
add_dependencies(vermeer_lang_corpus_tests vermeer_plugins)
