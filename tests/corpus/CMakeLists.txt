# A fixed subset of Debian's povray-examples compared against POV-Ray on
# every run: a scene that matched and stops matching fails the suite.
# POV-Ray's renders are cached in the build tree, so only a fresh build
# (as in CI) renders them all.
set(VERMEER_EXAMPLES_DIR "/usr/share/doc/povray/examples" CACHE PATH "Debian's povray-examples scenes")
add_test(NAME Corpus.PovrayExamplesSubsetKeepsMatching
  COMMAND vermeer compare --corpus "${VERMEER_EXAMPLES_DIR}"
          --expect "${CMAKE_CURRENT_SOURCE_DIR}/povray-examples.txt"
          +W160 +H120 --timeout 120 --jobs 1
          --cache "${CMAKE_BINARY_DIR}/povray-cache"
          -o "${CMAKE_BINARY_DIR}/test-artifacts/corpus")
math(EXPR vermeer_corpus_timeout "1200 * ${VERMEER_TEST_TIMEOUT_SCALE}")
set_tests_properties(Corpus.PovrayExamplesSubsetKeepsMatching PROPERTIES TIMEOUT ${vermeer_corpus_timeout})
