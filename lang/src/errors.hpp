#pragma once
// Error messages for the grammar's commit points, kept outside the grammar
// (PEGTL's error_message idiom), and the control that enforces the nesting
// limit: every rule that can recurse (unary operators, blocks, brackets,
// directives) counts one level, so 100,000 nested parentheses end in a
// clean error long before the stack does.

#include "grammar.hpp"

#include <string>
#include <string_view>

namespace vermeer::lang::grammar {

template <class Rule> inline constexpr const char* error_message = "syntax error";

template <> inline constexpr const char* error_message<expr_any> = "expected an expression";
template <> inline constexpr const char* error_message<vector_component> = "expected a vector component";
template <> inline constexpr const char* error_message<vector_close> = "expected ',' or '>' in the vector";
template <> inline constexpr const char* error_message<paren_close> = "expected ')'";
template <> inline constexpr const char* error_message<call_args> = "expected '(' after the function name";
template <> inline constexpr const char* error_message<color_value> = "expected a colour value";
template <> inline constexpr const char* error_message<color_body> = "expected a colour";
template <> inline constexpr const char* error_message<dot_member> = "expected a member name after '.'";
template <> inline constexpr const char* error_message<unary_operand> = "expected an expression after the operator";
template <> inline constexpr const char* error_message<mul_operand> = "expected an expression after the operator";
template <> inline constexpr const char* error_message<add_operand> = "expected an expression after the operator";
template <> inline constexpr const char* error_message<and_operand<false>> = "expected an expression after '&'";
template <> inline constexpr const char* error_message<and_operand<true>> = "expected an expression after '&'";
template <> inline constexpr const char* error_message<or_operand<false>> = "expected an expression after '|'";
template <> inline constexpr const char* error_message<or_operand<true>> = "expected an expression after '|'";
template <> inline constexpr const char* error_message<branch<false>> = "expected an expression in '?:'";
template <> inline constexpr const char* error_message<branch<true>> = "expected an expression in '?:'";
template <> inline constexpr const char* error_message<colon> = "expected ':'";
template <> inline constexpr const char* error_message<bracket_close> = "expected ']'";
template <> inline constexpr const char* error_message<brace_open> = "expected '{'";
template <> inline constexpr const char* error_message<declared_name> = "expected an identifier";
template <> inline constexpr const char* error_message<declared_target> = "expected an identifier";
template <> inline constexpr const char* error_message<equals> = "expected '='";
template <> inline constexpr const char* error_message<rvalue> = "expected a value";
template <> inline constexpr const char* error_message<condition> = "expected '(' condition ')'";
template <> inline constexpr const char* error_message<directive_end> = "expected '#end'";
template <> inline constexpr const char* error_message<name_condition> = "expected '(' identifier ')'";
template <> inline constexpr const char* error_message<tested_name> = "expected an identifier";
template <> inline constexpr const char* error_message<range_bounds> = "expected '(' low, high ')'";
template <> inline constexpr const char* error_message<for_head> = "expected '(' identifier, start, end [, step] ')'";
template <> inline constexpr const char* error_message<macro_parameters> = "expected '(' parameter names ')'";
template <> inline constexpr const char* error_message<string_body> = "unterminated string";
template <> inline constexpr const char* error_message<valid_utf8> = "invalid UTF-8 in a string";
template <> inline constexpr const char* error_message<comma> = "expected ','";
template <> inline constexpr const char* error_message<open_mode> = "expected 'read', 'write' or 'append'";
template <> inline constexpr const char* error_message<write_item> = "expected a value to write";
template <> inline constexpr const char* error_message<bracket_close_sym> = "expected ']'";
template <> inline constexpr const char* error_message<array_element> = "expected an array element";
template <> inline constexpr const char* error_message<file_end> = "unexpected";

/// What the input holds at p, for "found '...'" in messages.
std::string describe_token(const char* p, const char* end);

template <class Rule> inline constexpr bool counts_nesting = false;
template <> inline constexpr bool counts_nesting<unary> = true;
template <> inline constexpr bool counts_nesting<block_body> = true;
template <> inline constexpr bool counts_nesting<bracket_body> = true;
template <> inline constexpr bool counts_nesting<directive> = true;
template <> inline constexpr bool counts_nesting<array_initialiser> = true;

template <class Rule>
struct control : normal<Rule> {
  template <class Input, class... States>
  [[noreturn]] static void raise(const Input& in, States&&... st) {
    const std::string found = describe_token(in.current(), in.end());
    if constexpr (std::is_same_v<Rule, file_end>) {
      throw parse_error("unexpected " + found, in);
    } else if constexpr (std::is_same_v<Rule, brace_close>) {
      const ParseContext& ctx = find_context(st...);
      std::string message = "expected '}'";
      if (!ctx.open_blocks.empty()) {
        const OpenBlock& b = ctx.open_blocks.back();
        message += " to close '" + b.keyword + "' opened at " + std::to_string(b.line) + ":" +
                   std::to_string(b.column);
      }
      throw parse_error(message + ", found " + found, in);
    } else {
      throw parse_error(std::string(error_message<Rule>) + ", found " + found, in);
    }
  }

  template <class Input, class... States>
  static void start(const Input& in, States&&... st) {
    if constexpr (counts_nesting<Rule>) {
      ParseContext& ctx = find_context(st...);
      if (++ctx.depth > ctx.max_depth)
        throw parse_error("nesting deeper than " + std::to_string(ctx.max_depth) +
                              " levels (braces, parentheses, operators or directives)",
                          in);
      if constexpr (std::is_same_v<Rule, block_body>)
        ctx.open_blocks.push_back({ctx.last_word, ctx.last_line, ctx.last_column});
    }
  }
  template <class Input, class... States>
  static void success(const Input&, States&&... st) { leave(st...); }
  template <class Input, class... States>
  static void failure(const Input&, States&&... st) { leave(st...); }

 private:
  template <class... States>
  static void leave(States&&... st) {
    if constexpr (counts_nesting<Rule>) {
      ParseContext& ctx = find_context(st...);
      --ctx.depth;
      if constexpr (std::is_same_v<Rule, block_body>) ctx.open_blocks.pop_back();
    }
  }
};

}  // namespace vermeer::lang::grammar
