#pragma once
// `function { ... }` compiled to the stack program a plugin evaluates
// (vermeer/function.hpp, VM_PARAM_FUNCTION). POV-Ray 3.7 compiles a
// function where it is declared ("User-Defined Functions"): identifiers
// take the values they have there, and calls of other user functions are
// inlined here. What cannot run while rendering (pattern and pigment
// functions, strings, vectors) is reported when the function is handed to a
// plugin, not when it is declared: patterns may still use such functions.

#include "ast.hpp"
#include "values.hpp"

#include <vermeer/function.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vermeer::lang {

struct CompiledFunction {
  FunctionRef program;        ///< null when the function cannot be compiled
  std::string error;          ///< why not
  SourceLocation error_where;
};

/// The value a name or constant has where the function is declared (the
/// evaluator's scopes), or nullopt when undeclared.
using FunctionLookup = std::function<std::optional<Value>(const ast::Expr&)>;

CompiledFunction compile_function(const std::vector<std::string>& params, const ast::Item& body,
                                  const FunctionLookup& lookup);

}  // namespace vermeer::lang
