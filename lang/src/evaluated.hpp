#pragma once
// An evaluated item: what remains of a block's contents once directives,
// macros and includes have run and every expression has a value. The
// scene builder interprets these by keyword, with no scopes left to keep.

#include "values.hpp"

#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer::lang {

struct EItem {
  enum class Kind { Value, Keyword, Block };
  Kind kind = Kind::Value;
  std::string keyword;                 ///< Keyword, Block
  SourceLocation where;
  std::vector<Value> args;             ///< Value: one; Keyword: its arguments
  std::vector<SourceLocation> arg_where;
  std::vector<EItem> children;         ///< Block
  SourceLocation after;                ///< Keyword: the token after it
  std::string found;
};

}  // namespace vermeer::lang
