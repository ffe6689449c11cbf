#pragma once
// Runs the syntax tree: directives, scopes, macros and includes, and the
// evaluation of expressions. Items come out as EItems for the scene builder.
// Recursion the scene can drive is bounded: includes by the include depth,
// macros by the macro depth, nesting by the parser's limit, loops by the
// iteration limit.

#include "ast.hpp"
#include "evaluated.hpp"
#include "keywords.hpp"
#include "reporter.hpp"
#include "scene_builder.hpp"
#include "source_files.hpp"
#include "token_conditionals.hpp"

#include <vermeer/lang/load.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <fstream>
#include <list>
#include <map>
#include <memory>
#include <unordered_map>
#include <variant>

namespace vermeer::lang {

struct Macro {
  std::string name;
  std::vector<std::string> params;
  ast::SourceSpan body;
  SourceLocation where;
};

/// A macro parameter whose argument was an identifier: POV-Ray passes
/// those by reference ("Invoking Macros": "the parameter is an alias of the
/// identifier"), so assigning the parameter assigns the caller's identifier.
struct Ref {
  std::size_t scope = 0;
  std::string name;
};

/// A macro is held shared: a call keeps its definition alive while the body
/// runs (the body may redefine or #undef it) without copying it.
using MacroRef = std::shared_ptr<const Macro>;
using Symbol = std::variant<Value, MacroRef, Ref>;

class Evaluator {
 public:
  Evaluator(const LoadOptions& options, SourceFiles& files, const KeywordTable& keywords,
            Reporter& reporter, SceneBuilder& builder);

  /// Runs a whole scene file (already added to the SourceFiles).
  void run_scene(int file);

  double version() const { return version_; }
  bool version_given() const { return version_given_; }
  const SourceLocation& version_where() const { return version_where_; }

  // Expressions (expressions.cpp, builtins.cpp).
  Value eval(const ast::Expr& e);
  double eval_float(const ast::Expr& e, const char* what);

 private:
  enum class Flow { Normal, Break };
  struct Sink {
    virtual ~Sink() = default;
    virtual void take(EItem&& item) = 0;
    /// Whether literal runs may come whole (EItem::Kind::Literals).
    virtual bool keeps_literals() const { return false; }
  };
  struct Collect;
  struct TopLevel;

  Flow run_items(const ast::ItemList& items, Sink& sink);
  Flow run_item(const ast::Item& item, Sink& sink);
  Flow run_directive(const ast::Directive& d, Sink& sink);
  /// The clause of an #if/#ifdef/#ifndef that runs, or the first that
  /// matches in a #switch; kNoOffset (#switch: the clause count) for none.
  std::size_t chosen_clause(const ast::Directive& d);
  /// A text deferred at a conditional that opens or closes a block
  /// (token_conditionals.hpp): chooses the branch, parses again, runs.
  Flow run_deferred(const ast::DeferredText& deferred, Sink& sink);
  EItem evaluate_block(const ast::Item& item);
  void include(const ast::Directive& d, Sink& sink);
  // File directives (file_io.cpp).
  void fopen(const ast::Directive& d);
  void fclose(const ast::Directive& d);
  void read(const ast::Directive& d);
  void write(const ast::Directive& d);
  std::filesystem::path confined_path(const std::string& name, bool writing, const SourceLocation& where);
  struct OpenFile {
    std::fstream stream;
    bool writing = false;
    std::string name;
  };
  OpenFile& open_file(const ast::Directive& d);
  void invoke(const Macro& m, const ast::Expr& call, Sink& sink);
  std::shared_ptr<const ast::ItemList> parse_span(int file, std::size_t begin, std::size_t end,
                                                  std::size_t line, std::size_t column);
  Value macro_value(const Macro& m, const ast::Expr& call);
  Value call_builtin(const ast::Expr& e);
  Value geometry_query(const ast::Expr& e);
  Value binary(const std::string& op, const Value& a, const Value& b, const SourceLocation& where);
  Value color_expression(const ast::Expr& e);
  Value dot(const Value& v, const std::string& member, const SourceLocation& where);
  Value constant(const ast::Expr& e);
  Value array_expression(const ast::Expr& e);
  void fill_array(const ast::Expr& init, ArrayValue& array, std::size_t dim, std::size_t offset);
  Value index_expression(const ast::Expr& e);
  std::size_t flat_index(const ArrayValue& a, const std::vector<double>& indices, const SourceLocation& where);
  void assign_element(const ast::Directive& d, Value value);
  Value call_function(const FunctionValue& f, const ast::Expr& call);
  /// A macro call's arguments, each an expression or (split from a sum
  /// after an object, as POV-Ray's optional comma allows) a value already
  /// evaluated; `made` holds the expressions the split makes.
  struct MacroArgument {
    const ast::Expr* expr;
    std::optional<Value> value;
  };
  std::vector<MacroArgument> macro_arguments(const ast::Expr& call, std::size_t wanted, std::list<ast::Expr>& made);
  /// Makes `function { pattern { ... } }`'s program: a read of the pattern.
  void pattern_function(const ast::Item& pattern, FunctionValue& f);
  /// A function whose compiled program is what runs while parsing too
  /// (internal functions, pattern functions): the program, bound to the
  /// renderer's pigments and the scene's noise generator, at `args`.
  double call_program(const FunctionValue& f, const std::vector<double>& args, const ast::Expr& call);
  /// `function { pigment { ... } }` called while parsing: the pigment's
  /// colour (rgbft) at the point, from the renderer's pigments.
  Value call_pigment(const FunctionValue& f, const ast::Expr& call);
  Value call_spline(const SplineValue& s, const ast::Expr& call);
  Value call_value(const Value& v, const ast::Expr& call);
  Value block_value(const ast::Item& block);

  /// The symbol a name means here (references followed), or nullptr.
  const Symbol* lookup(const std::string& name) const;
  /// Where a name's symbol is (references followed): its scope (npos when
  /// undeclared), the symbol (null then) and the name it has there.
  struct Found {
    std::size_t scope;
    Symbol* symbol;
    const std::string* name;
  };
  Found find(const std::string& name);
  /// The scope and name that hold `name`'s value (references followed);
  /// scope == npos when undeclared.
  std::pair<std::size_t, std::string> resolve(const std::string& name) const;
  void declare(const std::string& name, Symbol value, bool local);
  /// Scope bookkeeping: how many non-global scopes hold each name, so a
  /// global name is found without searching a deep macro recursion's scopes.
  void assign(std::size_t scope, const std::string& name, Symbol value);
  void push_scope(std::unordered_map<std::string, Symbol> scope);
  void pop_scope();
  void undefine(const std::string& name);
  bool truth(const ast::Expr& e);
  std::string eval_string(const ast::Expr& e, const char* what);
  void console(const std::string& text);

  const LoadOptions& options_;
  SourceFiles& files_;
  const KeywordTable& keywords_;
  Reporter& reporter_;
  SceneBuilder& builder_;

  /// [0] is global; a deque, so pushing a scope moves no symbol.
  std::deque<std::unordered_map<std::string, Symbol>> scopes_;
  std::unordered_map<std::string, int> local_names_;
  /// Parameters of the user functions being evaluated, innermost last.
  std::vector<std::unordered_map<std::string, double>> function_frames_;
  /// call_program's bound programs, by the compiled one (kept alive here).
  std::map<const Function*, std::pair<FunctionRef, FunctionRef>> bound_programs_;
  /// call_pigment's bound reads of each pigment's five components, by the pigment.
  std::map<const description::Pigment*, FunctionRef> bound_pigments_;
  std::map<std::tuple<int, std::size_t, std::size_t>, std::shared_ptr<const ast::ItemList>> parsed_;
  /// Deferred texts parsed with a branch chosen.
  std::map<std::pair<const ast::DeferredText*, std::size_t>, std::shared_ptr<const ast::ItemList>> resolved_;
  std::map<std::string, int> loaded_;  ///< include path -> file index
  std::vector<std::filesystem::path> folders_;  ///< the folder of each file being run
  std::filesystem::path scene_folder_;
  std::map<int, std::unique_ptr<OpenFile>> files_open_;
  int next_file_ = 0;
  int include_depth_ = 0;
  int macro_depth_ = 0;
  /// When evaluation must stop (Limits::parse_seconds); checked at each
  /// loop iteration and macro call, the only ways a scene can run long.
  std::chrono::steady_clock::time_point deadline_;
  std::uint32_t time_checks_ = 0;  ///< the clock is read every 1024th check
  void check_parse_time(const SourceLocation& where);
  double version_ = 3.7;
  bool version_given_ = false;
  SourceLocation version_where_;
  uint64_t rand_state_[64] = {};
  int rand_streams_ = 0;
};

}  // namespace vermeer::lang
