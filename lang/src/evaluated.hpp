#pragma once
// An evaluated item: what remains of a block's contents once directives,
// macros and includes have run and every expression has a value. The
// scene builder interprets these by keyword, with no scopes left to keep.

#include "values.hpp"

#include <vermeer/source_location.hpp>

#include <memory>
#include <string>
#include <vector>

namespace vermeer::lang {

namespace ast { struct LiteralRun; }

struct EItem {
  /// Literals: a run of literal values left as the parser read them, in
  /// the blocks that take long lists (mesh2's vertex_vectors, ...).
  enum class Kind { Value, Keyword, Block, Literals };
  Kind kind = Kind::Value;
  std::string keyword;                 ///< Keyword, Block
  SourceLocation where;
  std::vector<Value> args;             ///< Value: one; Keyword: its arguments
  std::vector<SourceLocation> arg_where;
  std::vector<EItem> children;         ///< Block
  SourceLocation after;                ///< Keyword: the token after it
  std::string found;
  std::shared_ptr<const ast::LiteralRun> literals;  ///< Literals
};

}  // namespace vermeer::lang
