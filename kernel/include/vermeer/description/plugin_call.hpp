#pragma once
// A use of a plugin keyword in the scene description.

#include <vermeer/color.hpp>
#include <vermeer/math.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer::description {

/// One use of a plugin keyword: `sphere { <0,1,0>, 2 }` is keyword "sphere"
/// with the values the scene gave. Defaults are the loader's business.
struct PluginCall {
  std::string keyword;
  SourceLocation where;
  std::vector<Parameter> parameters;  ///< in the order written; given == true
};

}  // namespace vermeer::description
