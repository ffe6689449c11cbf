#pragma once
// The scene language's grammar: PEGTL rules only. The grammar is generic
// (a block is `keyword { item* }`) and keywords are data: whether a word is
// a keyword is decided by the table in the ParseContext, so plugins add
// syntax without a grammar change. Comments are whitespace. `must<>`
// marks commit points, so an error points where the input went wrong; the
// messages live in errors.hpp.
//
// Semantics follow the POV-Ray 3.7 documentation, "Scene Description
// Language" (3.2 "Language Basics", 3.3 "Language Directives").

#include "parse_context.hpp"
#include "token_conditionals.hpp"

#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

#include <charconv>
#include <cstdint>
#include <vector>

namespace vermeer::lang::grammar {

namespace pegtl = tao::pegtl;
using namespace tao::pegtl;

// ---------------------------------------------------------------- whitespace

/// `/* ... */`; POV-Ray's block comments nest ("Comments", 3.2.1.3). Matched
/// by a loop, not by recursion, so deep nesting cannot overflow the stack.
struct block_comment {
  using rule_t = block_comment;
  using subs_t = empty_list;
  template <apply_mode, rewind_mode, template <class...> class, template <class...> class,
            class Input, class... States>
  static bool match(Input& in, States&&...) {
    if (in.size(2) < 2 || in.peek_char(0) != '/' || in.peek_char(1) != '*') return false;
    const auto start = in.position();
    in.bump(2);
    long depth = 1;
    while (depth > 0) {
      if (in.size(2) < 2) throw parse_error("unterminated comment", start);
      const char a = in.peek_char(0), b = in.peek_char(1);
      if (a == '/' && b == '*') { ++depth; in.bump(2); }
      else if (a == '*' && b == '/') { --depth; in.bump(2); }
      else in.bump(1);
    }
    return true;
  }
};
struct line_comment : seq<two<'/'>, until<eolf>> {};
struct ws : sor<space, line_comment, block_comment> {};
struct sp : star<ws> {};
template <class R> struct pad : seq<R, sp> {};

template <char C> struct sym : pad<one<C>> {};
struct comma : sym<','> {};
struct semicolon : sym<';'> {};

// ---------------------------------------------------------------- words

/// A word of the kind K in the keyword table (WordKind::None: an identifier,
/// i.e. a word that is not reserved).
template <WordKind K>
struct word_of {
  using rule_t = word_of;
  using subs_t = empty_list;
  template <apply_mode, rewind_mode, template <class...> class, template <class...> class,
            class Input, class... States>
  static bool match(Input& in, States&&... st) {
    const std::size_t available = in.size(64);
    if (available == 0) return false;
    const char first = in.peek_char(0);
    if (!(std::isalpha(static_cast<unsigned char>(first)) || first == '_')) return false;
    std::size_t n = 1;
    while (true) {
      if (n >= in.size(n + 1)) break;
      const char c = in.peek_char(n);
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) break;
      ++n;
    }
    ParseContext& ctx = find_context(st...);
    const std::string_view word(in.current(), n);
    if (ctx.keywords->kind(word) != K) return false;
    if constexpr (K == WordKind::Statement) {
      ctx.last_word = std::string(word);
      ctx.last_line = in.line();
      ctx.last_column = in.column();
    }
    in.bump_in_this_line(n);
    return true;
  }
};

struct identifier : word_of<WordKind::None> {};
struct statement_word : word_of<WordKind::Statement> {};
struct constant_word : word_of<WordKind::Constant> {};
struct function_word : word_of<WordKind::Function> {};
struct color_word : word_of<WordKind::ColorWord> {};
struct color_prefix : word_of<WordKind::ColorPrefix> {};
struct color_component : word_of<WordKind::ColorComponent> {};
struct array_word : word_of<WordKind::Array> {};
/// Any word at all, reserved or not (after '.', in #ifdef).
struct any_word : pegtl::identifier {};

// ---------------------------------------------------------------- literals

/// `1`, `.5`, `2.`, `1e-3` ("Float Literals", 3.2.1.3.1).
struct digits : plus<digit> {};
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, digits> {};
struct number : seq<sor<seq<digits, opt<one<'.'>, star<digit>>>, seq<one<'.'>, digits>>, opt<exponent>> {};

/// `"text"` with backslash escapes ("String Literals", 3.2.1.7.1).
struct escaped : seq<one<'\\'>, not_one<'\r', '\n'>> {};
/// Strings are UTF-8, POV-Ray 3.7's default charset: a byte that begins no
/// valid UTF-8 sequence is an error at that byte rather than garbled text.
struct string_char : sor<escaped, utf8::not_one<'\r', '\n', '"'>> {};
struct string_end : one<'"'> {};
struct valid_utf8 : failure {};  // reached only through must<>, for its message
struct string_body
    : seq<star<string_char>, sor<string_end, seq<not_at<one<'\r', '\n'>>, not_at<eof>, must<valid_utf8>>>> {};
struct string_literal : seq<one<'"'>, must<string_body>> {};

// ---------------------------------------------------------------- expressions
// Precedence, loosest first ("Float Expressions: Operators", 3.2.1.3.3):
// ?:  then | then & then comparisons then + - then * / then unary - + !.
// Inside a vector literal `>` closes the vector, so the comparisons there
// leave out `>` and `>=` (InVector).

template <bool InVector> struct expression;
struct sum;
struct unary;
struct block;

struct expr_any : seq<expression<false>> {};
struct vector_open : sym<'<'> {};
struct vector_close : sym<'>'> {};
struct vector_component : seq<expression<true>> {};
/// Commas between components may be left out (`< -1 0 0 >` in woods.inc):
/// POV-Ray ends a component where no operator follows.
struct vector_literal : seq<vector_open, must<vector_component>, star<opt<comma>, vector_component>, opt<comma>, must<vector_close>> {};

struct paren_open : sym<'('> {};
struct paren_close : sym<')'> {};
struct parenthesised : seq<paren_open, must<expr_any>, must<paren_close>> {};

struct array_literal;
struct function_block;
struct argument : sor<array_literal, function_block, block, expr_any> {};
/// Commas between arguments are optional, as in POV-Ray (o_shapes.pov
/// leaves one out).
struct argument_list : opt<list<argument, opt<comma>>> {};
struct call_args : seq<paren_open, argument_list, must<paren_close>> {};
/// A function word not followed by '(' is a keyword (julia_fractal's `sqr`).
struct function_call : seq<pad<function_word>, at<one<'('>>, must<call_args>> {};
/// An identifier, or a macro call `Name(args)`.
struct identifier_use : seq<pad<identifier>, opt<call_args>> {};
struct constant : pad<constant_word> {};
struct number_token : pad<number> {};
struct string_token : pad<string_literal> {};

/// Colour expressions ("Color Expressions", 3.2.1.6): `rgb <1,0,0>`,
/// `color red 1 green .5`, `color White filter .5`; `color` is optional.
struct color_value : seq<sum> {};
struct color_modifier : seq<pad<color_component>, must<color_value>> {};
struct color_prefixed : seq<pad<color_prefix>, must<color_value>, star<color_modifier>> {};
struct component_keyword;
/// Not a component used as a keyword (`png "f.png" filter all 0.5`).
struct color_modifiers : seq<not_at<component_keyword>, plus<color_modifier>> {};
struct color_plain : seq<color_value, star<color_modifier>> {};
struct color_body : sor<color_prefixed, color_modifiers, color_plain> {};
struct color_keyworded : seq<pad<color_word>, must<color_body>> {};
struct color_expression : sor<color_keyworded, color_prefixed, color_modifiers> {};

struct primary : sor<number_token, string_token, parenthesised, vector_literal, color_expression,
                     function_call, constant, identifier_use> {};
struct dot_member : pad<any_word> {};
/// Not before a digit: `<1 .5 0>` is three components.
struct dot_access : seq<one<'.'>, not_at<digit>, must<dot_member>> {};
/// `A[i]`: no commit point, so `Name [0.5 color Red]` in a map still reads
/// as a name and a bracket group when it is not an index.
struct index_open : sym<'['> {};
struct index_close : sym<']'> {};
struct index_access : seq<index_open, expr_any, index_close> {};
struct postfix : seq<primary, star<sor<dot_access, index_access>>> {};

struct unary_operator : pad<one<'-', '+', '!'>> {};
struct unary_operand : seq<unary> {};
/// Recursive; guarded by the nesting limit (see errors.hpp's control).
struct unary : sor<seq<unary_operator, must<unary_operand>>, postfix> {};

struct mul_operator : pad<one<'*', '/'>> {};
struct mul_operand : seq<unary> {};
struct product : seq<unary, star<mul_operator, must<mul_operand>>> {};

struct add_operator : pad<one<'+', '-'>> {};
struct add_operand : seq<product> {};
struct sum : seq<product, star<add_operator, must<add_operand>>> {};

template <bool InVector>
struct compare_operator
    : pad<sor<string<'<', '='>, string<'>', '='>, string<'!', '='>, one<'<'>, one<'>'>, one<'='>>> {};
template <>
struct compare_operator<true> : pad<sor<string<'<', '='>, string<'!', '='>, one<'<'>, one<'='>>> {};
// Comparisons may backtrack: `<0,0,0> <1,1,1>` (two vectors, comma left
// out) must not commit to a comparison.
/// `<` starts a comparison only where it does not start a vector literal
/// (a lookahead without commit points).
struct vector_ahead : seq<vector_open, expression<true>, star<opt<comma>, expression<true>>, vector_close> {};
template <bool InVector> struct comparison_step : seq<not_at<vector_ahead>, compare_operator<InVector>, sum> {};
template <bool InVector> struct comparison : seq<sum, star<comparison_step<InVector>>> {};

struct and_operator : sym<'&'> {};
template <bool InVector> struct and_operand : seq<comparison<InVector>> {};
template <bool InVector> struct conjunction : seq<comparison<InVector>, star<and_operator, must<and_operand<InVector>>>> {};

struct or_operator : sym<'|'> {};
template <bool InVector> struct or_operand : seq<conjunction<InVector>> {};
template <bool InVector> struct disjunction : seq<conjunction<InVector>, star<or_operator, must<or_operand<InVector>>>> {};

struct question : sym<'?'> {};
struct colon : sym<':'> {};
template <bool InVector> struct branch : seq<expression<InVector>> {};
template <bool InVector>
struct conditional : seq<disjunction<InVector>, opt<question, must<branch<InVector>>, must<colon>, must<branch<InVector>>>> {};
template <bool InVector> struct expression : seq<conditional<InVector>> {};

// ---------------------------------------------------------------- items
// Everything inside a block, and the file itself, is a list of items
// (DESIGN-NOTES 10): directives, blocks, keyword items, bracket groups,
// bare values; commas between items are optional.

struct item;
struct items : star<item> {};

struct brace_open : sym<'{'> {};
struct brace_close : sym<'}'> {};
/// The inside of a block; guarded by the nesting limit.
struct block_body : seq<items, must<brace_close>> {};
struct keyword_arguments : star<opt<comma>, expr_any> {};
struct bracket_open_sym : sym<'['> {};
struct bracket_close_sym : sym<']'> {};
struct block : seq<pad<statement_word>, brace_open, block_body> {};
/// `function (a, b) { a*b }`: a block with parameter names.
struct kw_function : TAO_PEGTL_KEYWORD("function") {};
/// x, y, z, u, v are the usual parameter names, reserved words elsewhere.
struct function_parameter : pad<sor<identifier, constant_word>> {};
struct function_parameters : seq<paren_open, opt<list<function_parameter, comma>>, must<paren_close>> {};
/// height_field's `function 300, 300 { ... }` gives a resolution first.
struct function_resolution : seq<expr_any, opt<comma>, expr_any> {};
struct function_block : seq<pad<kw_function>, sor<function_parameters, function_resolution>, must<brace_open>, block_body> {};
/// `phong 0.5`, `area_light <1,0,0>, <0,0,1>, 5, 5`, `shadowless`; and a
/// colour component used as a keyword (`filter all 0.5` in an image_map).
struct component_keyword : seq<color_component, at<sp, statement_word>> {};
/// A function name not followed by '(' is a keyword: julia_fractal's
/// `sqr`, text's `internal 1`.
struct function_keyword : seq<function_word, not_at<sp, one<'('>>> {};
struct keyword_item : seq<pad<sor<statement_word, component_keyword, function_keyword>>, keyword_arguments> {};
/// `array[2][3]` with an optional initialiser `{ {1, 2, 3}, {4, 5, 6} }`.
struct array_dimension : seq<bracket_open_sym, must<expr_any>, must<bracket_close_sym>> {};
struct array_element;
struct array_initialiser : seq<brace_open, opt<list<array_element, opt<comma>>>, opt<comma>, must<brace_close>> {};
struct array_element : sor<array_initialiser, function_block, block, expr_any> {};
struct array_literal : seq<pad<array_word>, plus<array_dimension>, opt<array_initialiser>> {};
struct bracket_open : sym<'['> {};
struct bracket_close : sym<']'> {};
struct bracket_body : seq<items, must<bracket_close>> {};
/// `[0.5 color White]` in maps.
struct bracket_group : seq<bracket_open, bracket_body> {};
/// `pigment { White filter .95 }`, `[0.5 White transmit 1]`: an item that
/// is an identifier (or a macro call) followed by colour components is that
/// colour modified, as POV-Ray's Parse_Colour reads it; otherwise the
/// components would make a second, black colour (POV-Ray's
/// interior/crystal.pov). Only as a whole item: inside an expression
/// (`color red V blue V`) a component word ends the value before it.
struct color_named_item : seq<identifier_use, not_at<component_keyword>, plus<color_modifier>> {};
struct value_item : sor<color_named_item, expr_any> {};

// ---------------------------------------------------------------- directives
// "Language Directives", 3.3.

struct hash : seq<one<'#'>, sp> {};
template <class Word> struct directive_word : pad<Word> {};

struct kw_declare : TAO_PEGTL_KEYWORD("declare") {};
struct kw_local : TAO_PEGTL_KEYWORD("local") {};
struct kw_undef : TAO_PEGTL_KEYWORD("undef") {};
struct kw_include : TAO_PEGTL_KEYWORD("include") {};
struct kw_version : TAO_PEGTL_KEYWORD("version") {};
struct kw_if : TAO_PEGTL_KEYWORD("if") {};
struct kw_ifdef : TAO_PEGTL_KEYWORD("ifdef") {};
struct kw_ifndef : TAO_PEGTL_KEYWORD("ifndef") {};
struct kw_elseif : TAO_PEGTL_KEYWORD("elseif") {};
struct kw_else : TAO_PEGTL_KEYWORD("else") {};
struct kw_end : TAO_PEGTL_KEYWORD("end") {};
struct kw_switch : TAO_PEGTL_KEYWORD("switch") {};
struct kw_case : TAO_PEGTL_KEYWORD("case") {};
struct kw_range : TAO_PEGTL_KEYWORD("range") {};
struct kw_break : TAO_PEGTL_KEYWORD("break") {};
struct kw_while : TAO_PEGTL_KEYWORD("while") {};
struct kw_for : TAO_PEGTL_KEYWORD("for") {};
struct kw_macro : TAO_PEGTL_KEYWORD("macro") {};
struct kw_debug : TAO_PEGTL_KEYWORD("debug") {};
struct kw_warning : TAO_PEGTL_KEYWORD("warning") {};
struct kw_error : TAO_PEGTL_KEYWORD("error") {};
struct kw_default : TAO_PEGTL_KEYWORD("default") {};

struct declared_name : pad<identifier> {};
struct declared_index : seq<bracket_open_sym, must<expr_any>, must<bracket_close_sym>> {};
/// `#declare deprecated once "message" Name = ...` (3.7): parsed; the
/// deprecation is not reported.
struct kw_deprecated : TAO_PEGTL_KEYWORD("deprecated") {};
struct kw_once : TAO_PEGTL_KEYWORD("once") {};
struct deprecation : seq<pad<kw_deprecated>, opt<pad<kw_once>>, opt<string_token>> {};
struct declared_target : seq<opt<deprecation>, declared_name, star<declared_index>> {};
struct equals : sym<'='> {};
/// `#declare T = texture {...} texture {...}`: a layered texture.
struct kw_texture : TAO_PEGTL_KEYWORD("texture") {};
struct texture_layer : seq<pad<kw_texture>, brace_open, block_body> {};
struct layered_texture : seq<texture_layer, plus<texture_layer>> {};
struct directive;
/// `#declare X = #include "mesh.inc"`, `#declare S = #if (A) box {...} #else sphere {...} #end`:
/// the directive's single resulting item is the value.
struct directive_value : seq<at<one<'#'>>, directive> {};
struct rvalue : sor<array_literal, function_block, layered_texture, block, directive_value, expr_any> {};
struct condition : seq<paren_open, must<expr_any>, must<paren_close>> {};
struct directive_end : seq<hash, directive_word<kw_end>> {};

struct d_declare : seq<directive_word<kw_declare>, must<declared_target>, must<equals>, must<rvalue>, opt<semicolon>> {};
struct d_local : seq<directive_word<kw_local>, must<declared_target>, must<equals>, must<rvalue>, opt<semicolon>> {};
struct d_undef : seq<directive_word<kw_undef>, must<declared_name>> {};
struct d_include : seq<directive_word<kw_include>, must<expr_any>> {};
struct d_version : seq<directive_word<kw_version>, must<expr_any>, opt<semicolon>> {};

struct elseif_clause : seq<hash, directive_word<kw_elseif>, must<condition>, items> {};
struct else_clause : seq<hash, directive_word<kw_else>, items> {};
struct d_if : seq<directive_word<kw_if>, must<condition>, items, star<elseif_clause>, opt<else_clause>, must<directive_end>> {};

struct tested_name : pad<any_word> {};
struct name_condition : seq<paren_open, must<tested_name>, star<declared_index>, must<paren_close>> {};
struct d_ifdef : seq<directive_word<kw_ifdef>, must<name_condition>, items, opt<else_clause>, must<directive_end>> {};
struct d_ifndef : seq<directive_word<kw_ifndef>, must<name_condition>, items, opt<else_clause>, must<directive_end>> {};

struct range_bounds : seq<paren_open, must<expr_any>, must<comma>, must<expr_any>, must<paren_close>> {};
struct case_clause : seq<hash, directive_word<kw_case>, must<condition>, items> {};
struct range_clause : seq<hash, directive_word<kw_range>, must<range_bounds>, items> {};
struct switch_else : seq<hash, directive_word<kw_else>, items> {};
struct d_switch : seq<directive_word<kw_switch>, must<condition>, star<sor<case_clause, range_clause>>, opt<switch_else>, must<directive_end>> {};
struct d_break : directive_word<kw_break> {};

struct d_while : seq<directive_word<kw_while>, must<condition>, items, must<directive_end>> {};
struct for_head : seq<paren_open, must<declared_name>, must<comma>, must<expr_any>, must<comma>, must<expr_any>,
                      opt<comma, must<expr_any>>, must<paren_close>> {};
struct d_for : seq<directive_word<kw_for>, must<for_head>, items, must<directive_end>> {};

/// A macro's body, stored as text and parsed where the macro is used
/// (DESIGN-NOTES 10). Scans to the `#end` that matches the `#macro`,
/// skipping strings, comments and balanced nested directives; stops before
/// that `#end`.
struct macro_body {
  using rule_t = macro_body;
  using subs_t = empty_list;
  template <apply_mode, rewind_mode, template <class...> class, template <class...> class,
            class Input, class... States>
  static bool match(Input& in, States&&...) {
    long depth = 0;
    while (!in.empty()) {
      const char c = in.peek_char(0);
      if (c == '"') {
        in.bump(1);
        while (!in.empty() && in.peek_char(0) != '"' && in.peek_char(0) != '\n') {
          in.bump(in.peek_char(0) == '\\' && in.size(2) >= 2 ? 2 : 1);
        }
        if (!in.empty() && in.peek_char(0) == '"') in.bump(1);
      } else if (c == '/' && in.size(2) >= 2 && in.peek_char(1) == '/') {
        while (!in.empty() && in.peek_char(0) != '\n') in.bump(1);
      } else if (c == '/' && in.size(2) >= 2 && in.peek_char(1) == '*') {
        if (!block_comment::match<apply_mode::nothing, rewind_mode::required, nothing, normal>(in)) in.bump(1);
      } else if (c == '#') {
        std::size_t n = 1;
        while (n < in.size(n + 1) && (in.peek_char(n) == ' ' || in.peek_char(n) == '\t')) ++n;
        std::size_t w = n;
        while (w < in.size(w + 1) && (std::isalnum(static_cast<unsigned char>(in.peek_char(w))) || in.peek_char(w) == '_')) ++w;
        const std::string_view word(in.current() + n, w - n);
        if (word == "end") {
          if (depth == 0) return true;
          --depth;
        } else if (word == "if" || word == "ifdef" || word == "ifndef" || word == "while" ||
                   word == "for" || word == "switch" || word == "macro") {
          ++depth;
        }
        in.bump(w);
      } else {
        in.bump(1);
      }
    }
    return true;  // at the end of input; `#end` is then reported missing
  }
};
/// Commas are optional, as POV-Ray's Parse_Comma makes them (shapes3.inc
/// leaves one out, and ends a list with one).
struct macro_parameters : seq<paren_open, opt<list<declared_name, opt<comma>>>, opt<comma>, must<paren_close>> {};
struct d_macro : seq<directive_word<kw_macro>, must<declared_name>, must<macro_parameters>, macro_body, must<directive_end>> {};

// File input and output ("File I/O Directives", 3.3.1.6).
struct kw_fopen : TAO_PEGTL_KEYWORD("fopen") {};
struct kw_fclose : TAO_PEGTL_KEYWORD("fclose") {};
struct kw_read : TAO_PEGTL_KEYWORD("read") {};
struct kw_write : TAO_PEGTL_KEYWORD("write") {};
struct kw_append : TAO_PEGTL_KEYWORD("append") {};
struct open_mode : pad<sor<kw_read, kw_write, kw_append>> {};
struct d_fopen : seq<directive_word<kw_fopen>, must<declared_name>, must<expr_any>, must<open_mode>> {};
struct d_fclose : seq<directive_word<kw_fclose>, must<declared_name>> {};
struct d_read : seq<directive_word<kw_read>, must<paren_open>, must<declared_name>, star<opt<comma>, declared_name>,
                    opt<comma>, must<paren_close>> {};
struct write_item : seq<expr_any> {};
struct d_write : seq<directive_word<kw_write>, must<paren_open>, must<declared_name>, star<opt<comma>, write_item>,
                     opt<comma>, must<paren_close>> {};

struct d_debug : seq<directive_word<kw_debug>, must<expr_any>> {};
struct d_warning : seq<directive_word<kw_warning>, must<expr_any>> {};
struct d_error : seq<directive_word<kw_error>, must<expr_any>> {};
/// `#default { finish { ... } }`; records "#default" as the open block.
struct default_word {
  using rule_t = default_word;
  using subs_t = empty_list;
  template <apply_mode A, rewind_mode M, template <class...> class Action, template <class...> class Control,
            class Input, class... States>
  static bool match(Input& in, States&&... st) {
    const std::size_t line = in.line(), column = in.column() - 1;
    if (!pegtl::match<kw_default, A, M, Action, Control>(in, st...)) return false;
    ParseContext& ctx = find_context(st...);
    ctx.last_word = "#default";
    ctx.last_line = line;
    ctx.last_column = column;  // the '#', one column before the word
    return true;
  }
};
struct d_default : seq<directive_word<default_word>, must<brace_open>, block_body> {};

struct directive_body : sor<d_declare, d_local, d_undef, d_include, d_version, d_ifdef, d_ifndef, d_if,
                            d_switch, d_break, d_while, d_for, d_macro, d_debug, d_warning, d_error,
                            d_default, d_fopen, d_fclose, d_read, d_write> {};
/// Thrown where a conditional opens or closes a block (`#if (A) merge {
/// #else union { #end`): the parser defers the rest of the text from the
/// current top-level item (token_conditionals.hpp).
struct DeferredConditional {
  std::size_t offset;  ///< of the conditional's '#' in the parsed text
};
/// Consumes nothing; throws DeferredConditional before such a conditional.
struct conditional_guard {
  using rule_t = conditional_guard;
  using subs_t = empty_list;
  template <apply_mode, rewind_mode, template <class...> class, template <class...> class,
            class Input, class... States>
  static bool match(Input& in, States&&... st) {
    if (in.empty() || in.peek_char(0) != '#') return true;
    ParseContext& ctx = find_context(st...);
    const auto offset = static_cast<std::size_t>(in.current() - ctx.text.data());
    if (ctx.balanced_conditionals.count(offset)) return true;
    const auto layout = scan_conditional(ctx.text, offset);
    if (layout && layout->unbalanced()) throw DeferredConditional{offset};
    ctx.balanced_conditionals.insert(offset);
    return true;
  }
};
/// Guarded by the nesting limit: `#if` inside `#if` recurses.
struct directive : seq<conditional_guard, hash, directive_body> {};

/// A run of literal numbers and vectors (`<1, 2, 3>, <4, 5, 6>, ...`), the
/// bulk of mesh2, polygon and prism bodies: scanned in one pass straight
/// into an ast::LiteralRun (kept in the ParseContext by offset), not a tree
/// node per token. It ends before a literal that an operator follows, so
/// `1, 2 + 3` leaves `2 + 3` to the expression rules.
struct literal_run {
  using rule_t = literal_run;
  using subs_t = empty_list;
  static constexpr std::size_t kMinimum = 4;

  static bool digit_at(const char* p, const char* e) { return p < e && *p >= '0' && *p <= '9'; }
  static const char* skip_space(const char* p, const char* e) {
    while (p < e) {
      const char c = *p;
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') { ++p; continue; }
      if (c == '/' && p + 1 < e && p[1] == '/') {
        while (p < e && *p != '\n') ++p;
        continue;
      }
      break;
    }
    return p;
  }
  /// A number at p (signed only when `sign`): its end, or null; its value
  /// when `Read`.
  template <bool Read>
  static const char* number_at(const char* p, const char* e, bool sign, double& value) {
    bool negative = false;
    if (sign && p < e && (*p == '-' || *p == '+')) {
      negative = *p == '-';
      p = skip_space(p + 1, e);
    }
    const char* start = p;
    while (digit_at(p, e)) ++p;
    if (p < e && *p == '.') {
      ++p;
      while (digit_at(p, e)) ++p;
    }
    if (p == start || (p == start + 1 && *start == '.')) return nullptr;
    if (p < e && (*p == 'e' || *p == 'E')) {
      const char* k = p + 1;
      if (k < e && (*k == '+' || *k == '-')) ++k;
      if (digit_at(k, e)) {
        while (digit_at(k, e)) ++k;
        p = k;
      }
    }
    if (p < e && (std::isalnum(static_cast<unsigned char>(*p)) || *p == '_')) return nullptr;
    if constexpr (Read) {
      std::from_chars(start, p, value);
      if (negative) value = -value;
    }
    return p;
  }
  /// A literal at p (a number, or a vector of 2 to 5 numbers): its end, or
  /// null; its component count in `n` (and the components in `out` when
  /// `Read`).
  template <bool Read>
  static const char* literal_at(const char* p, const char* e, bool sign, double* out, int& n) {
    if (p < e && *p == '<') {
      const char* k = skip_space(p + 1, e);
      for (int c = 0; c < 5; ++c) {
        const char* q = number_at<Read>(k, e, true, out[c]);
        if (!q) return nullptr;
        k = skip_space(q, e);
        if (k < e && *k == '>') {
          if (c < 1) return nullptr;
          n = c + 1;
          return k + 1;
        }
        if (!(k < e && *k == ',')) return nullptr;
        k = skip_space(k + 1, e);
      }
      return nullptr;
    }
    n = 1;
    return number_at<Read>(p, e, sign, out[0]);
  }
  /// An operator after a literal: the literal belongs to an expression.
  static bool operator_char(char c) {
    return c == '+' || c == '-' || c == '*' || c == '/' || c == '?' || c == ':' || c == '&' || c == '|' ||
           c == '=' || c == '!' || c == '>' || c == '.' || c == '[' || c == '(';
  }

  template <apply_mode, rewind_mode, template <class...> class, template <class...> class, class Input,
            class... States>
  static bool match(Input& in, States&&... st) {
    // Two passes: the first finds the literals (where each starts, its
    // size), so the second reads the values into arrays of the exact size,
    // never moved as they grow.
    const char* const begin = in.current();
    const char* const e = in.end();
    std::vector<std::uint32_t> starts;
    std::vector<unsigned char> sizes;
    double unused[5];
    int n = 0, next_n = 0;
    const char* start = begin;
    const char* end = literal_at<false>(begin, e, true, unused, n);
    const char* last = nullptr;  // the end of the last literal taken
    auto take = [&] {
      starts.push_back(static_cast<std::uint32_t>(start - begin));
      sizes.push_back(static_cast<unsigned char>(n));
      last = end;
    };
    while (end) {
      const char* k = skip_space(end, e);
      const char c = k < e ? *k : '\0';
      if (c == ',') {
        take();
        start = skip_space(k + 1, e);
        end = literal_at<false>(start, e, true, unused, n);
        continue;
      }
      if (c == '<') {
        // Another vector, or a comparison.
        const char* after = literal_at<false>(k, e, false, unused, next_n);
        if (!after) break;
        take();
        start = k;
        n = next_n;
        end = after;
        continue;
      }
      if (operator_char(c)) break;
      take();
      start = k;
      end = literal_at<false>(k, e, false, unused, n);
    }
    if (sizes.size() < kMinimum) return false;
    // A run longer than 4 GB would not fit the offsets: left to the
    // expression rules.
    if (static_cast<std::size_t>(last - begin) > UINT32_MAX) return false;

    auto run = std::make_shared<ast::LiteralRun>();
    std::size_t total = 0;
    for (unsigned char size : sizes) total += size;
    run->numbers.reserve(total);
    run->positions.reserve(sizes.size());
    int line = static_cast<int>(in.line()), column = static_cast<int>(in.column());
    const char* counted = begin;  // line and column are those of `counted`
    double values[5];
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const char* at = begin + starts[i];
      for (; counted < at; ++counted) {
        if (*counted == '\n') { ++line; column = 1; }
        else ++column;
      }
      run->positions.emplace_back(line, column);
      literal_at<true>(at, e, true, values, n);
      run->numbers.insert(run->numbers.end(), values, values + n);
    }
    run->sizes = std::move(sizes);
    ParseContext& ctx = find_context(st...);
    ctx.literal_runs[static_cast<std::size_t>(begin - ctx.text.data())] = std::move(run);
    in.bump(static_cast<std::size_t>(last - begin));
    return true;
  }
};

/// Consumes nothing; notes where a top-level item begins (depth 0), where
/// a deferred conditional's text starts.
struct item_marker {
  using rule_t = item_marker;
  using subs_t = empty_list;
  template <apply_mode, rewind_mode, template <class...> class, template <class...> class,
            class Input, class... States>
  static bool match(Input& in, States&&... st) {
    ParseContext& ctx = find_context(st...);
    if (ctx.depth == 0) {
      ctx.item_begin = static_cast<std::size_t>(in.current() - ctx.text.data());
      ctx.item_line = in.line();
      ctx.item_column = in.column();
    }
    return true;
  }
};

/// A '#' that no directive word follows: POV-Ray's Parse_Directive passes
/// over it (image_size.pov ends a line with one).
struct stray_hash : seq<one<'#'>, sp, not_at<ranges<'a', 'z', 'A', 'Z', '_'>>> {};

struct item : seq<item_marker, sor<directive, function_block, block, keyword_item, bracket_group, seq<literal_run, sp>,
                                   value_item, comma, semicolon, stray_hash>> {};

struct file_end : eof {};
/// A whole file, an included file, or a macro body used as statements.
struct file : seq<sp, items, must<file_end>> {};

}  // namespace vermeer::lang::grammar

namespace tao::pegtl {
// The custom rules, described to analyze<>(): each consumes input when it
// succeeds.
template <class Name>
struct analyze_traits<Name, vermeer::lang::grammar::block_comment> : analyze_any_traits<> {};
template <class Name, vermeer::lang::WordKind K>
struct analyze_traits<Name, vermeer::lang::grammar::word_of<K>> : analyze_any_traits<> {};
template <class Name>
struct analyze_traits<Name, vermeer::lang::grammar::macro_body> : analyze_opt_traits<> {};
template <class Name>
struct analyze_traits<Name, vermeer::lang::grammar::default_word> : analyze_any_traits<> {};
template <class Name>
struct analyze_traits<Name, vermeer::lang::grammar::literal_run> : analyze_any_traits<> {};
template <class Name>
struct analyze_traits<Name, vermeer::lang::grammar::conditional_guard> : analyze_opt_traits<> {};
template <class Name>
struct analyze_traits<Name, vermeer::lang::grammar::item_marker> : analyze_opt_traits<> {};
}  // namespace tao::pegtl
