#pragma once
// The state a parse carries: the keyword table the grammar consults, the
// nesting depth guard, and the open blocks for "expected '}'" messages.

#include "keywords.hpp"

#include <cstddef>
#include <string>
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
