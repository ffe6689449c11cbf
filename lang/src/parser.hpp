#pragma once
// Text to syntax tree: runs the PEGTL grammar and converts its parse tree
// into the AST of ast.hpp.

#include "ast.hpp"
#include "keywords.hpp"

#include <vermeer/source_location.hpp>

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vermeer::lang {

/// A syntax error with its position.
struct ParseFailure {
  std::string message;
  SourceLocation where;
};

struct ParseInput {
  std::string_view text;
  std::string name;        ///< file name for positions
  std::size_t byte = 0;    ///< where text starts in its file
  std::size_t line = 1, column = 1;
  int file = -1;           ///< index in SourceFiles, for macro bodies
};

/// Parses an item list (a file, an included file, a macro body). Throws
/// ParseFailure.
std::shared_ptr<const ast::ItemList> parse_items(const ParseInput& input, const KeywordTable& keywords,
                                                 int max_depth);

/// Whether `analyze<>()` finds no rule that could loop without consuming
/// input (for the tests).
std::size_t analyze_grammar();

}  // namespace vermeer::lang
