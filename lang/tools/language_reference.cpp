// Prints docs/language.md: the language reference generated from the
// keyword table and the plugins found in the folder given (the build's
// plugins folder).
//   vermeer_language_reference build/plugins > docs/language.md

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/reference.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  vermeer::PluginRegistry registry;
  try {
    for (int i = 1; i < argc; ++i) registry.load_directory(argv[i]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vermeer_language_reference: %s\n", e.what());
    return 1;
  }
  std::fputs(vermeer::lang::language_reference_markdown(&registry.catalog()).c_str(), stdout);
  return 0;
}
