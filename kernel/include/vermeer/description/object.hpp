#pragma once
// Objects in the scene description: a primitive (a plugin call) or a CSG
// node with children (POV-Ray 3.7 documentation, "Constructive Solid
// Geometry"), each with its placement, texture and modifiers.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>
#include <vermeer/description/interior.hpp>
#include <vermeer/description/motion.hpp>
#include <vermeer/description/plugin_call.hpp>
#include <vermeer/description/texture.hpp>

#include <memory>
#include <string>
#include <vector>

namespace vermeer::description {

/// An object's texture, shared by the copies of the object (copy on
/// write, as VectorList shares a mesh's lists): the language copies an
/// object at every use (`object { Ball }`, a macro's result), and a
/// texture is large (about 1.7 kB with its vectors), so a copy shares the
/// one its source has until one of them changes it. Reading is `*t` or
/// `t->`; `edit()` gives a texture of the object's own to change.
class SharedTexture {
 public:
  /// The default texture, shared by every object that has no other.
  SharedTexture() : data_(default_texture()) {}
  SharedTexture(Texture texture) : data_(std::make_shared<Texture>(std::move(texture))) {}
  SharedTexture& operator=(Texture texture) {
    data_ = std::make_shared<Texture>(std::move(texture));
    return *this;
  }

  const Texture& operator*() const { return *data_; }
  const Texture* operator->() const { return data_.get(); }
  /// The texture, made this object's own first if another shares it.
  Texture& edit() {
    if (data_.use_count() > 1) data_ = std::make_shared<Texture>(*data_);
    return *data_;
  }
  /// Whether two share one texture.
  bool shares(const SharedTexture& other) const { return data_ == other.data_; }

 private:
  static std::shared_ptr<Texture> default_texture() {
    static const std::shared_ptr<Texture> none = std::make_shared<Texture>();
    return none;
  }
  std::shared_ptr<Texture> data_;
};

enum class ObjectKind {
  Primitive,     ///< `shape` names the plugin
  Union,         ///< every child's surface; split into its parts for acceleration unless clipped/bounded/inverted
  Merge,         ///< the union's outer surface only: no surface inside another child
  Intersection,  ///< the points inside every child
  Difference,    ///< the points inside the first child and no other
};

struct Object {
  ObjectKind kind = ObjectKind::Primitive;
  PluginCall shape;              ///< ObjectKind::Primitive
  std::vector<Object> children;  ///< CSG kinds, in the order written
  /// This object's space to its parent's (the world for a top-level
  /// object): a child's world transform is its ancestors' times its own.
  Mat4 transform{1.0};
  /// Meaningful when `textured`; otherwise the object takes the texture of
  /// its nearest textured CSG ancestor, or this one (the #default texture)
  /// if none is (POV-Ray 3.7, "CSG": children without a texture inherit).
  SharedTexture texture;
  /// Textures its surface's hits may name (SurfaceHit::texture): mesh2's
  /// texture_list, a mesh's triangle textures; in this object's space.
  std::vector<Texture> texture_list;
  /// The object's interior (ior, fade); a CSG's children without one of
  /// their own share their parent's, as in POV-Ray.
  Interior interior;
  bool textured = false;         ///< the scene gave this object a texture
  /// `interior_texture { ... }` (POV-Ray 3.7, "Interior Texture"): the
  /// texture of the surface's inner side, where the ray meets the surface
  /// from inside (its normal points away from the viewer). Meaningful when
  /// `interior_textured`; children without one inherit their CSG parent's.
  SharedTexture interior_texture;  ///< shared by copies, as `texture` (copy on write)
  bool interior_textured = false;
  bool no_shadow = false;        ///< applies to the whole subtree
  bool inverse = false;          ///< inside and outside swapped
  bool hollow = false;           ///< for media: the inside is not solid (stored, passed on)
  /// clipped_by: only the surface inside every one of these is kept; the
  /// clip objects are in this object's space.
  std::vector<Object> clipped_by;
  /// bounded_by: a ray that misses all of these skips the object (POV-Ray's
  /// manual bounding; may cut the object off if too small, as in POV-Ray).
  std::vector<Object> bounded_by;
  /// Motion over the shutter (a Vermeer extension, motion.hpp); applies to
  /// the whole subtree.
  Motion motion;
};

/// Calls f on `object` and on each of its descendants (CSG children; not the
/// clip or bounding objects, whose surfaces are never seen).
template <class F>
void for_each_object(const Object& object, F&& f) {
  f(object);
  for (const Object& child : object.children) for_each_object(child, f);
}

}  // namespace vermeer::description
