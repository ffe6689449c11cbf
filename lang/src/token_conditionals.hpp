#pragma once
// Conditionals that open or close blocks. POV-Ray's directives work on
// tokens (POV-Ray 3.7 documentation, 3.3.2 "Conditional Directives"), so a
// branch may hold half a block:
//
//   #if (UseMerge) merge { #else union { #end   ... }      (shapes.inc)
//
// Our grammar builds a tree, so such a conditional cannot be an item of its
// own. The parser finds it with scan_conditional() and defers the rest of
// the text from the item it stands in (ast::Item::Kind::Deferred); when
// evaluation reaches that item, the evaluator chooses the branch (with the
// ordinary directive rules) and parses the text again with every other
// part of the conditional blanked to spaces. Blanking keeps every byte,
// line and column where it was, so positions in the re-parsed text are
// the file's own.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vermeer::lang {

inline constexpr std::size_t kNoOffset = static_cast<std::size_t>(-1);

/// Where the parts of one conditional directive lie in a text (offsets).
struct ConditionalLayout {
  enum class Kind { If, Ifdef, Ifndef, Switch };
  struct Clause {
    std::size_t head = 0;        ///< the '#' of #if, #elseif, #else, #case, #range
    std::size_t body_begin = 0;  ///< just after the head (its ')' or its word)
    std::size_t body_end = 0;    ///< the '#' of the next clause or of #end
    /// #switch: the '#' of a #break at the clause's own directive level.
    std::size_t break_at = kNoOffset;
    bool balanced = true;        ///< braces balanced within the body
  };
  Kind kind = Kind::If;
  std::size_t begin = 0;  ///< the '#' of the opening directive
  std::size_t end = 0;    ///< just after '#end'
  std::vector<Clause> clauses;  ///< for #switch the first "clause" is the text before any #case

  /// Whether some branch opens or closes a block.
  bool unbalanced() const;
};

/// The conditional whose '#' is at `at` (#if, #ifdef, #ifndef, #switch),
/// or nullopt when there is none there or its shape is broken (the
/// grammar then reports the error).
std::optional<ConditionalLayout> scan_conditional(std::string_view text, std::size_t at);

/// A directive open at some offset: its word and the offset of its '#'.
struct OpenDirective {
  std::string word;
  std::size_t at = 0;
};
/// The nesting directives (#if, #while, #macro, ...) open at `offset`,
/// outermost first.
std::vector<OpenDirective> open_directives(std::string_view text, std::size_t offset);

/// `text` with [begin, end) turned to spaces, line ends kept.
void blank(std::string& text, std::size_t begin, std::size_t end);

/// The line and column of `offset` in `text`, whose first byte is at
/// (line, column).
std::pair<std::size_t, std::size_t> position_at(std::string_view text, std::size_t offset, std::size_t line,
                                                std::size_t column);

}  // namespace vermeer::lang
