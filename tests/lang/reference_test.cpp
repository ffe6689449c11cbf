// docs/language.md is generated from the keyword table and the plugins'
// declarations; it must say what the code says.

#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/lang/reference.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace vermeer::lang::test {
namespace {

TEST(LanguageReference, DocsMatchTheKeywordTable) {
  PluginRegistry registry;
  registry.load_directory(VERMEER_PLUGIN_BUILD_DIR);
  const std::string generated = language_reference_markdown(&registry.catalog());
  std::ifstream in(std::filesystem::path(VERMEER_SOURCE_DIR) / "docs" / "language.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == generated)
      << "docs/language.md is out of date; regenerate it with\n"
         "  build/lang/vermeer_language_reference build/plugins > docs/language.md";
}

TEST(LanguageReference, ListsEveryReservedWordOnceWithAStatus) {
  const std::string doc = language_reference_markdown(nullptr);
  for (const char* word : {"sphere_sweep", "isosurface", "media", "trace", "fopen", "array", "spline", "rgbft",
                           "clock_delta", "bitwise_xor", "vturbulence"}) {
    const std::string row = std::string("| `") + word + "` |";
    const auto first = doc.find(row);
    EXPECT_NE(first, std::string::npos) << word;
    EXPECT_EQ(doc.find(row, first + 1), std::string::npos) << word << " listed twice";
  }
  // The plugins' keywords are what works.
  PluginRegistry registry;
  registry.load_directory(VERMEER_PLUGIN_BUILD_DIR);
  const std::string with_plugins = language_reference_markdown(&registry.catalog());
  EXPECT_NE(with_plugins.find("| `sphere` | works | the `sphere` primitive plugin |"), std::string::npos);
  EXPECT_NE(doc.find("| `sphere` | parsed only |"), std::string::npos);
}

}  // namespace
}  // namespace vermeer::lang::test
