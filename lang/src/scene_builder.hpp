#pragma once
// Evaluated blocks to scene description data, by keyword: the language's
// own statements (camera, light_source, object, union, pigment, finish,
// texture, background, global_settings) and the plugins' keywords, typed by
// their declarations (DESIGN-NOTES 4).

#include "evaluated.hpp"
#include "reporter.hpp"

#include <vermeer/description/scene.hpp>
#include <vermeer/plugin_declaration.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>

namespace vermeer::lang {

class SceneBuilder {
 public:
  /// `max_elements`: the most entries a list block (vertex_vectors, ...) may announce.
  SceneBuilder(Reporter& reporter, const PluginCatalog* plugins, uint64_t max_elements = 100'000'000);

  /// A top-level item: placed in the scene.
  void add(const EItem& item);
  /// A block as a value (`#declare X = sphere {...}`, a macro's result);
  /// nullopt for statements that are not rendered yet (warned).
  std::optional<Value> value_of(const EItem& block);
  /// `#default { ... }`.
  void set_default(const EItem& block);
  /// The global settings read so far (a function called while parsing
  /// draws the scene's noise).
  const description::GlobalSettings& globals() const { return scene_.globals; }

  /// The scene, with POV-Ray 3.7's assumed_gamma rule applied.
  description::Scene finish(double version, bool version_given, const SourceLocation& version_where);

  /// Whether `keyword` names a block this builder can turn into a value.
  bool makes_value(const std::string& keyword) const;
  /// Whether `keyword` is a plugin's list parameter (`vertex_vectors { n, ... }`),
  /// whose literal runs may come whole (EItem::Kind::Literals).
  bool takes_list(const std::string& keyword) const;

  /// How a plugin's file parameter (VM_PARAM_FILE) is found: as an
  /// #include file is, from the file being read. Without one, as written.
  using FileFinder = std::function<std::optional<std::filesystem::path>(const std::string& name)>;
  void set_file_finder(FileFinder finder) { find_file_ = std::move(finder); }

 private:
  ObjectValue primitive(const PluginDeclaration& decl, const EItem& block);
  ObjectValue object(const EItem& block);
  ObjectValue csg(const EItem& block);
  bool object_modifier(ObjectValue& object, const EItem& item, bool csg_texture = false);
  void clip_or_bound(ObjectValue& object, const EItem& block);
  /// An object inside a CSG, clipped_by or bounded_by block.
  ObjectValue child_object(const EItem& item, const std::string& owner);
  description::Pigment pigment(const EItem& block, description::Pigment base);
  /// A light reaching the scene, its looks_like objects with it.
  void add_light(description::Light light);
  std::vector<description::ColorMapEntry> color_map(const EItem& block);
  /// `image_map { [type] "file" modifiers }` ("Image Map").
  /// `bump_map { ... }` when `bump_size` is given: also bump_size (into
  /// it) and use_index; its values are data, not gamma-decoded.
  description::ImageMap image_map(const EItem& block, double* bump_size = nullptr);
  /// `warp { turbulence | repeat | black_hole | cylindrical | ... }` ("Warp").
  description::Warp warp(const EItem& block);
  description::Finish finish_block(const EItem& block, description::Finish base);
  /// Glossy `blur` and `samples` in reflection and interior (a Vermeer extension).
  double glossy_blur(const EItem& item);
  int glossy_samples(const EItem& item);
  void reflection_block(const EItem& block, description::Finish& finish);
  void irid_block(const EItem& block, description::Finish& finish);
  description::Interior interior(const EItem& block, description::Interior base);
  description::Texture texture(const EItem& block, description::Texture base);
  description::Texture patterned_texture(const EItem& block, const description::Texture& base);
  description::Texture material_map_texture(const EItem& block);
  std::vector<description::TextureMapEntry> texture_map(const EItem& block);
  std::vector<description::PigmentMapEntry> pigment_map(const EItem& block);
  /// Applies `m` to every pattern a transform of the texture moves.
  static void move_patterns(description::Texture& t, const Mat4& m);
  description::Normal normal(const EItem& block, description::Normal base);
  std::vector<description::SlopeMapEntry> slope_map(const EItem& block);
  std::vector<description::NormalMapEntry> normal_map(const EItem& block);
  /// `material { texture { ... } interior { ... } }`, or a declared one, on an object.
  void material(ObjectValue& object, const EItem& block);
  description::SkySphere sky_sphere(const EItem& block, description::SkySphere base);
  description::Fog fog(const EItem& block, description::Fog base);
  description::Rainbow rainbow(const EItem& block);
  description::Camera camera(const EItem& block);
  description::Light light(const EItem& block);
  void global_settings(const EItem& block);
  std::optional<Mat4> transform_item(const EItem& item);
  Mat4 transform_block(const EItem& block);
  /// `motion { ... }`, a Vermeer extension (description/motion.hpp).
  description::Motion motion(const EItem& block);
  Parameter parameter(const ParameterDeclaration& decl, const std::string& owner, const EItem& item);
  Parameter positional(const ParameterDeclaration& decl, const std::string& owner, const Value& value,
                       const SourceLocation& where);
  /// `face_textures`, when given, receives face_indices' texture_list
  /// indices (one or three per face), each with its face's position in the
  /// list, instead of their being reported as not rendered.
  Parameter list_parameter(const ParameterDeclaration& decl, const std::string& owner, const EItem& block,
                           std::vector<std::pair<std::size_t, double>>* face_textures = nullptr);
  /// One component block (`sphere { <c>, r, strength s scale 2 }` in a
  /// blob) appended to the list parameter `component_<keyword>`. With
  /// `textures`, the block's own textures (a mesh triangle's `texture { T }`,
  /// or its corners' `texture_list { T1, T2, T3 }`) are appended there
  /// instead of being reported.
  void component_entry(VectorList& list, const std::string& owner, const EItem& block,
                       std::vector<description::Texture>* textures = nullptr);
  void add_parameter(description::PluginCall& call, Parameter p);
  std::string accepted(const PluginDeclaration& decl, bool modifiers) const;

  double one_float(const EItem& item);
  Color5 one_color(const EItem& item);
  const Value& one_value(const EItem& item);

  Reporter& reporter_;
  const PluginCatalog* plugins_;
  uint64_t max_elements_;
  FileFinder find_file_;
  description::Scene scene_;
  /// The #default texture, shared by every object made without one of its
  /// own (copy on write: an object's texture is edited as its own copy).
  description::SharedTexture default_texture_;
  bool camera_given_ = false;
  bool gamma_given_ = false;
  std::set<std::string> list_keywords_;
};

}  // namespace vermeer::lang
