#pragma once
// The state a parse carries: the keyword table the grammar consults, the
// nesting depth guard, and the open blocks for "expected '}'" messages.

#include "ast.hpp"
#include "keywords.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace vermeer::lang {

struct OpenBlock {
  std::string keyword;
  std::size_t line = 0, column = 0;
};

struct ParseContext {
  const KeywordTable* keywords = nullptr;
  int depth = 0;
  int max_depth = 1000;
  std::string last_word;  ///< the last statement keyword matched, for messages
  std::size_t last_line = 0, last_column = 0;
  std::vector<OpenBlock> open_blocks;
  /// The text being parsed, and where its current top-level item began
  /// (for a deferred conditional, token_conditionals.hpp).
  std::string_view text;
  std::size_t item_begin = 0, item_line = 1, item_column = 1;
  /// Offsets of conditionals already found balanced (backtracking may try one again).
  std::unordered_set<std::size_t> balanced_conditionals;
  /// The literal runs the scanner read, by offset in the text.
  std::unordered_map<std::size_t, std::shared_ptr<ast::LiteralRun>> literal_runs;
};

/// Finds the ParseContext among a rule's states (PEGTL passes its own
/// parse-tree state too).
inline ParseContext* context_of(ParseContext& c, ParseContext*) { return &c; }
template <class S>
ParseContext* context_of(S&, ParseContext* found) { return found; }
template <class... States>
ParseContext& find_context(States&... st) {
  ParseContext* found = nullptr;
  ((found = context_of(st, found)), ...);
  return *found;
}

}  // namespace vermeer::lang
