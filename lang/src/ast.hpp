#pragma once
// The syntax tree: what the parser makes of a file, an included file or a
// macro body. Every node keeps its file, line and column. Directives are
// items like any other (DESIGN-NOTES 10), so any item list may hold them.

#include <vermeer/source_location.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace vermeer::lang::ast {

struct Item;

struct Expr {
  enum class Kind {
    Number,      ///< number
    String,      ///< text
    Identifier,  ///< text; a declared value
    Constant,    ///< text: x, pi, clock, version...
    Vector,      ///< operands: 2 to 5 components
    Unary,       ///< text: the operator; operands[0]
    Binary,      ///< operands with operators between them, left to right, one precedence level
    Ternary,     ///< operands: condition, then, else
    Call,        ///< text: built-in function; operands: arguments
    MacroCall,   ///< text: macro name; operands: arguments
    Dot,         ///< text: member; operands[0]
    Color,       ///< text: prefix (rgb, ..., or empty); operands: base (0 or 1); modifiers
    Block,       ///< block: a block used as a value (a macro argument)
    Array,       ///< operands: dimensions; elements: the initialiser (ArrayInit), if any
    ArrayInit,   ///< elements: values or nested initialisers
    Index,       ///< operands: the array, the index
  };
  Kind kind = Kind::Number;
  SourceLocation where;
  double number = 0;
  std::string text;
  std::vector<Expr> operands;
  std::vector<std::string> operators;
  /// Colour modifiers `red 1 filter .5`: component names and values.
  std::vector<std::string> modifier_names;
  std::vector<Expr> modifier_values;
  std::shared_ptr<const Item> block;
  std::vector<Expr> elements;
  bool has_init = false;
};

/// Where a macro body lies in its file, to be parsed at its use.
struct SourceSpan {
  int file = -1;
  std::size_t begin = 0, end = 0;  ///< byte offsets
  std::size_t line = 1, column = 1;
};

struct Directive;

/// A run of literal numbers and vectors (the bulk of mesh2, polygon and
/// prism bodies), flat: read by the grammar's scanner straight into these
/// arrays, shared by the AST and the evaluated items, never a node per
/// token.
struct LiteralRun {
  std::vector<double> numbers;                ///< every component, in order
  std::vector<unsigned char> sizes;           ///< each literal's component count (1: a float)
  std::vector<std::pair<int, int>> positions; ///< each literal's line and column
};

/// The rest of a text from the item that holds a conditional opening or
/// closing a block (token_conditionals.hpp): parsed again, with the branch
/// chosen, when evaluation reaches it.
struct DeferredText {
  std::string text;        ///< from the item's first byte to the end of the parsed text
  std::string name;        ///< file name for positions
  int file = -1;           ///< index in SourceFiles
  std::size_t byte = 0;    ///< where text starts in its file
  std::size_t line = 1, column = 1;
  std::size_t trigger = 0; ///< offset in text of the conditional the parser met
};

struct Item {
  enum class Kind { Block, Keyword, Value, Bracket, Directive, Literals, Deferred };
  Kind kind = Kind::Value;
  SourceLocation where;
  std::string keyword;       ///< Block, Keyword
  std::vector<Expr> args;    ///< Keyword: its arguments; Value: the value
  std::vector<Item> items;   ///< Block, Bracket: the contents
  /// The token after a keyword item, for "expected a float after 'phong', found '}'".
  SourceLocation after;
  std::string found;
  std::shared_ptr<const Directive> directive;
  std::vector<std::string> params;  ///< Block `function (a, b) {...}`
  std::shared_ptr<const LiteralRun> literals;    ///< Literals
  std::shared_ptr<const DeferredText> deferred;  ///< Deferred
};

using ItemList = std::vector<Item>;

struct Clause {
  enum class Kind { If, Elseif, Else, Case, Range };
  Kind kind = Kind::If;
  SourceLocation where;
  std::vector<Expr> exprs;  ///< condition; case value; range low and high
  ItemList items;
};

struct Directive {
  enum class Kind {
    Declare, Local, Undef, Include, Version, If, Ifdef, Ifndef, Switch, Break, While, For,
    Macro, Debug, Warning, Error, Default, Fopen, Fclose, Read, Write,
  };
  Kind kind = Kind::Declare;
  SourceLocation where;
  std::string name;                 ///< declared / undefined / tested / loop / macro name
  std::vector<std::string> params;  ///< macro parameters; #read targets; #fopen mode
  std::vector<Expr> indices;        ///< #declare A[i][j] = ...
  std::vector<Expr> exprs;          ///< value, file name, condition, loop bounds...
  std::vector<Clause> clauses;      ///< #if / #switch branches
  ItemList items;                   ///< loop and #default bodies
  SourceSpan body;                  ///< #macro
  SourceLocation body_where;
};

}  // namespace vermeer::lang::ast
