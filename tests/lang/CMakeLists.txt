vermeer_add_test(vermeer_lang_tests
  SOURCES grammar_test.cpp evaluator_test.cpp scene_test.cpp errors_test.cpp appearance_scene_test.cpp
    pigment_scene_test.cpp
  LIBS vermeer::lang taocpp::pegtl)
target_include_directories(vermeer_lang_tests PRIVATE ${PROJECT_SOURCE_DIR}/lang/src)
