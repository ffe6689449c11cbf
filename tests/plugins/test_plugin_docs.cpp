// Documentation generated from plugin declarations: the `vermeer plugins`
// listing and the Markdown of docs/plugins/.

#include <vermeer/kernel/plugin_docs.hpp>
#include <vermeer/kernel/plugin_registry.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace vermeer {
namespace {

ParameterDeclaration parameter(std::string name, vm_param_type type, bool positional, bool required,
                               ParameterValue default_value, std::string description) {
  return ParameterDeclaration{std::move(name),       type, positional, required, std::move(default_value),
                              std::move(description)};
}

PluginDeclaration sphere() {
  PluginDeclaration p;
  p.kind = VM_PLUGIN_PRIMITIVE;
  p.keyword = "sphere";
  p.summary = "a sphere";
  p.file = "/build/plugins/sphere.so";
  p.parameters = {
      parameter("center", VM_PARAM_VECTOR, true, true, Vec3(0), "centre of the sphere"),
      parameter("radius", VM_PARAM_FLOAT, true, false, 1.0, "its radius"),
      parameter("steps", VM_PARAM_INT, false, false, 3.0, ""),
      parameter("hollow", VM_PARAM_BOOL, false, false, false, "hollow inside"),
  };
  return p;
}

PluginDeclaration box() {
  PluginDeclaration p;
  p.kind = VM_PLUGIN_PRIMITIVE;
  p.keyword = "box";
  p.summary = "a box";
  p.file = "/build/plugins/box.so";
  return p;
}

PluginDeclaration perspective() {
  PluginDeclaration p;
  p.kind = VM_PLUGIN_CAMERA;
  p.keyword = "perspective";
  p.file = "/build/plugins/perspective.so";
  p.parameters = {
      parameter("angle", VM_PARAM_FLOAT, false, false, 67.5, "field of view | degrees"),
      parameter("location", VM_PARAM_VECTOR, false, false, Vec3(0, 0, -5), "where it is"),
  };
  return p;
}

TEST(PluginDocs, ValuesAreWrittenAsInAScene) {
  EXPECT_EQ(format_parameter_value(0.1), "0.1");  // shortest round trip, not 0.10000000000000001
  EXPECT_EQ(format_parameter_value(-3.0), "-3");
  EXPECT_EQ(format_parameter_value(Vec3(1, 2.5, -3)), "<1, 2.5, -3>");
  EXPECT_EQ(format_parameter_value(Color5{1, 0, 0.5, 0, 1}), "rgbft <1, 0, 0.5, 0, 1>");
  EXPECT_EQ(format_parameter_value(std::string("text")), "\"text\"");
  EXPECT_EQ(format_parameter_value(true), "on");
  EXPECT_EQ(format_parameter_value(false), "off");
}

TEST(PluginDocs, TextListsKindKeywordFileAndEveryParameterSorted) {
  PluginCatalog catalog;
  // Out of order on purpose: the listing sorts by kind, then keyword.
  catalog.plugins = {perspective(), sphere(), box()};
  EXPECT_EQ(describe_plugins_text(catalog),
            "primitive box: a box\n"
            "  file: /build/plugins/box.so\n"
            "  (no parameters)\n"
            "\n"
            "primitive sphere: a sphere\n"
            "  file: /build/plugins/sphere.so\n"
            "  center  vector  positional  required     centre of the sphere\n"
            "  radius  float   positional  default 1    its radius\n"
            "  steps   int     named       default 3\n"
            "  hollow  bool    named       default off  hollow inside\n"
            "\n"
            "camera perspective\n"
            "  file: /build/plugins/perspective.so\n"
            "  angle     float   named  default 67.5        field of view | degrees\n"
            "  location  vector  named  default <0, 0, -5>  where it is\n");
}

TEST(PluginDocs, TextOfAnEmptyCatalogSaysSo) {
  EXPECT_EQ(describe_plugins_text(PluginCatalog{}), "no plugins loaded\n");
}

TEST(PluginDocs, MarkdownSectionHasSyntaxAndParameterTable) {
  EXPECT_EQ(describe_plugin_markdown(sphere()),
            "## `sphere` (primitive)\n"
            "\n"
            "a sphere\n"
            "\n"
            "```\n"
            "sphere { <center> [, radius] [steps INT] [hollow] }\n"
            "```\n"
            "\n"
            "| Parameter | Type | Placement | Default | Description |\n"
            "|---|---|---|---|---|\n"
            "| `center` | vector | positional | required | centre of the sphere |\n"
            "| `radius` | float | positional | `1` | its radius |\n"
            "| `steps` | int | named | `3` |  |\n"
            "| `hollow` | bool | named | `off` | hollow inside |\n"
            "\n"
            "Plugin file: `sphere.so`\n");
}

TEST(PluginDocs, MarkdownPageGroupsByKindAndEscapesTableCells) {
  PluginCatalog catalog;
  catalog.plugins = {perspective(), box()};
  EXPECT_EQ(describe_plugins_markdown(catalog),
            "# Plugins\n"
            "\n"
            "Generated from the plugins' own declarations; do not edit by hand.\n"
            "\n"
            "## Primitives\n"
            "\n"
            "### `box` (primitive)\n"
            "\n"
            "a box\n"
            "\n"
            "```\n"
            "box { }\n"
            "```\n"
            "\n"
            "No parameters.\n"
            "\n"
            "Plugin file: `box.so`\n"
            "\n"
            "## Cameras\n"
            "\n"
            "### `perspective` (camera)\n"
            "\n"
            "```\n"
            "perspective { [angle FLOAT] [location <VECTOR>] }\n"
            "```\n"
            "\n"
            "| Parameter | Type | Placement | Default | Description |\n"
            "|---|---|---|---|---|\n"
            "| `angle` | float | named | `67.5` | field of view \\| degrees |\n"
            "| `location` | vector | named | `<0, 0, -5>` | where it is |\n"
            "\n"
            "Plugin file: `perspective.so`\n");
}

TEST(PluginDocs, DescribesLoadedPluginsFromTheirDescriptors) {
  PluginRegistry registry;
  registry.load_directory(VERMEER_TEST_PLUGIN_DIR);
  const std::string text = describe_plugins_text(registry.catalog());
  const std::string file = (std::filesystem::path(VERMEER_TEST_PLUGIN_DIR) / "test_ball.so").string();
  EXPECT_NE(text.find("primitive test_ball: a ball for the loader's tests\n  file: " + file + "\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\n  tint    color   named       default rgbft <0.5, 0.25, 0, 0, 0>  a colour\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\nlight test_lamp: a light for the loader's tests\n"), std::string::npos) << text;
  const std::string markdown = describe_plugins_markdown(registry.catalog());
  EXPECT_NE(markdown.find("test_ball { <center> [, radius] [depth INT] [hollow] [tint COLOR] [label \"STRING\"] }"),
            std::string::npos)
      << markdown;
}

}  // namespace
}  // namespace vermeer
