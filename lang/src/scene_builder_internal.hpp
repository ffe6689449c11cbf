#pragma once
// Helpers shared by the SceneBuilder's translation units.

#include "evaluated.hpp"

#include <vermeer/parameters.hpp>

#include <string>

namespace vermeer::lang {

/// Whole statements of real POV-Ray syntax that are not rendered yet: a
/// warning, and the scene goes on.
bool ignored_statement(const std::string& keyword);

/// POV-Ray syntax inside an object that its plugin does not take yet
/// (mesh's triangle list, mesh2's texture_list): warned, not an error.
bool povray_item_not_rendered_yet(const std::string& object, const std::string& item);

/// POV-Ray's object keywords (shapes and CSG), rendered or not.
bool is_pov_shape(const std::string& keyword);

/// A value in a plugin block whose declaration we do not have: typed by
/// what it is.
ParameterValue untyped(const Value& v);

}  // namespace vermeer::lang
