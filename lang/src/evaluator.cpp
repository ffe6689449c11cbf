#include "evaluator.hpp"
#include "function_compiler.hpp"

#include "parser.hpp"
#include "transforms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>

namespace vermeer::lang {

struct Evaluator::Collect : Sink {
  std::vector<EItem> items;
  bool literals = false;  ///< keep literal runs whole (a list block)
  void take(EItem&& item) override { items.push_back(std::move(item)); }
  bool keeps_literals() const override { return literals; }
};

struct Evaluator::TopLevel : Sink {
  SceneBuilder& builder;
  explicit TopLevel(SceneBuilder& b) : builder(b) {}
  void take(EItem&& item) override { builder.add(item); }
};

Evaluator::Evaluator(const LoadOptions& options, SourceFiles& files, const KeywordTable& keywords,
                     Reporter& reporter, SceneBuilder& builder)
    : options_(options), files_(files), keywords_(keywords), reporter_(reporter), builder_(builder) {
  // Capped at a year so that a huge limit cannot overflow the clock.
  const double seconds = std::clamp(options.limits.parse_seconds, 0.0, 3.2e7);
  deadline_ = std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  scopes_.emplace_back();
  // Declare=NAME=FLOAT options come before the scene (POV-Ray 3.7
  // documentation, "Declare=IDENTIFIER=FLOAT").
  for (const auto& [name, value] : options.declares) scopes_[0][name] = Value{value};
}

void Evaluator::run_scene(int file) {
  const SourceFile& f = files_.at(file);
  scene_folder_ = f.path.empty() ? std::filesystem::path{} : f.path.parent_path();
  folders_.push_back(scene_folder_);
  // Plugins' file parameters (VM_PARAM_FILE) are found as #include files are.
  builder_.set_file_finder([this](const std::string& name) {
    return SourceFiles::find_include(name, folders_.empty() ? scene_folder_ : folders_.back(), scene_folder_,
                                     options_.library_paths);
  });
  const auto items = parse_span(file, 0, f.text.size(), 1, 1);
  TopLevel top(builder_);
  run_items(*items, top);
  folders_.pop_back();
}

std::shared_ptr<const ast::ItemList> Evaluator::parse_span(int file, std::size_t begin, std::size_t end,
                                                           std::size_t line, std::size_t column) {
  const auto key = std::make_tuple(file, begin, end);
  if (auto it = parsed_.find(key); it != parsed_.end()) return it->second;
  const SourceFile& f = files_.at(file);
  ParseInput input;
  input.text = std::string_view(f.text).substr(begin, end - begin);
  input.name = f.name;
  input.byte = begin;
  input.line = line;
  input.column = column;
  input.file = file;
  try {
    auto items = parse_items(input, keywords_, options_.limits.nesting_depth);
    // A large file (a mesh include of tens of megabytes) is parsed again if
    // it is included again, rather than keeping its tree for the whole load.
    constexpr std::size_t kCachedTextLimit = std::size_t{4} << 20;
    if (end - begin <= kCachedTextLimit) parsed_[key] = items;
    return items;
  } catch (const ParseFailure& e) {
    reporter_.fail(e.where, e.message);
  }
}

Evaluator::Found Evaluator::find(const std::string& name) {
  // One hash lookup per scope searched, and no copy of the name: this runs
  // for every identifier a macro-heavy scene evaluates.
  const std::string* n = &name;
  std::size_t top = scopes_.size();
  // A reference points to a scope outside its own, so following them ends.
  while (true) {
    Found f{std::string::npos, nullptr, n};
    auto search = [&](std::size_t i) {
      auto& scope = scopes_[i];
      const auto it = scope.find(*n);
      if (it == scope.end()) return false;
      f = {i, &it->second, &it->first};
      return true;
    };
    const auto local = local_names_.find(*n);
    if (local == local_names_.end() || local->second == 0) {
      search(0);
    } else {
      for (std::size_t i = top; i-- > 0;)
        if (search(i)) break;
    }
    if (!f.symbol) return f;
    const Ref* r = std::get_if<Ref>(f.symbol);
    if (!r) return f;
    top = std::min(f.scope, r->scope + 1);
    n = &r->name;
  }
}

std::pair<std::size_t, std::string> Evaluator::resolve(const std::string& name) const {
  const Found f = const_cast<Evaluator*>(this)->find(name);
  return {f.scope, *f.name};
}

const Symbol* Evaluator::lookup(const std::string& name) const { return const_cast<Evaluator*>(this)->find(name).symbol; }

void Evaluator::declare(const std::string& name, Symbol value, bool local) {
  // "#declare vs. #local" (3.3.2.2), as POV-Ray 3.7's parser does it:
  // #local makes or replaces the identifier of the current macro or include
  // file; #declare replaces the identifier where it is already visible
  // (innermost first), else makes a global one. Either one, given a macro
  // parameter passed by reference, assigns the caller's identifier.
  auto& current = scopes_.back();
  if (local) {
    auto it = current.find(name);
    if (it != current.end() && std::holds_alternative<Ref>(it->second)) {
      if (const Found f = find(name); f.symbol) { *f.symbol = std::move(value); return; }
    }
    if (it != current.end()) { it->second = std::move(value); return; }
    assign(scopes_.size() - 1, name, std::move(value));
    return;
  }
  if (const Found f = find(name); f.symbol) { *f.symbol = std::move(value); return; }
  scopes_.front()[name] = std::move(value);
}

void Evaluator::assign(std::size_t scope, const std::string& name, Symbol value) {
  auto [it, inserted] = scopes_[scope].insert_or_assign(name, std::move(value));
  (void)it;
  if (inserted && scope > 0) ++local_names_[name];
}

// A name's count stays in local_names_ at zero: a macro called in a loop
// would otherwise add and remove its parameters' entries at every call.
void Evaluator::push_scope(std::unordered_map<std::string, Symbol> scope) {
  for (const auto& entry : scope) ++local_names_[entry.first];
  scopes_.push_back(std::move(scope));
}

void Evaluator::pop_scope() {
  for (const auto& entry : scopes_.back()) --local_names_[entry.first];
  scopes_.pop_back();
}

void Evaluator::undefine(const std::string& name) {
  for (std::size_t i = scopes_.size(); i-- > 0;) {
    if (scopes_[i].erase(name)) {
      if (i > 0) --local_names_[name];
      return;
    }
  }
}

void Evaluator::console(const std::string& text) {
  if (options_.console) options_.console(text);
  else std::cerr << text;
}

Evaluator::Flow Evaluator::run_items(const ast::ItemList& items, Sink& sink) {
  for (const auto& item : items)
    if (run_item(item, sink) == Flow::Break) return Flow::Break;
  return Flow::Normal;
}

void Evaluator::pattern_function(const ast::Item& pattern, FunctionValue& f) {
  // `function { pattern { ... } }` ("User-Defined Functions"): the
  // pattern's value at the point, with its modifiers (turbulence, warps,
  // transforms, frequency, wave type), unclamped (fnintern.cpp's f_pattern
  // is Evaluate_TPat's value: hexagon's third colour is 2). Described as a
  // read of a pigment of that pattern, so the kernel evaluates it with its
  // own patterns, while rendering and while parsing (its colour map, the
  // identity ramp [0 rgb 0] to [1 rgb 1], keeps it a complete pigment).
  EItem body = evaluate_block(pattern);
  body.keyword = "pigment";
  const std::optional<Value> v = builder_.value_of(body);
  const auto* p = v ? std::get_if<PigmentValue>(&*v) : nullptr;
  if (!p) return;
  auto ramp = std::make_shared<description::Pigment>(p->pigment);
  ramp->color_map = {{0.0, Color5{}}, {1.0, Color5{1.0, 1.0, 1.0, 0.0, 0.0}}};
  ramp->pigment_map.clear();
  auto program = std::make_shared<Function>();
  program->parameters = {"x", "y", "z"};
  program->where = pattern.where;
  program->code = {{FunctionOpCode::Argument, 0}, {FunctionOpCode::Argument, 1}, {FunctionOpCode::Argument, 2},
                   {FunctionOpCode::Read, 0}};
  program->pigment_reads = {{std::move(ramp), FunctionPigmentRead::PatternValue}};
  f.program = std::move(program);
  f.compile_error.reset();
}

EItem Evaluator::evaluate_block(const ast::Item& item) {
  if (item.kind == ast::Item::Kind::Block && item.keyword == "function") {
    // A function's body runs when it is called, with its parameters bound.
    EItem out;
    out.kind = EItem::Kind::Block;
    out.keyword = "function";
    out.where = item.where;
    FunctionValue f;
    f.params = item.params;
    f.body = std::make_shared<const ast::Item>(item);
    // Compiled here, where its identifiers have the values POV-Ray gives them.
    CompiledFunction compiled = compile_function(item.params, item, [this](const ast::Expr& e) -> std::optional<Value> {
      if (e.kind == ast::Expr::Kind::Constant) {
        // A word the parser cannot evaluate is the compiler's error, not the scene's.
        try { return constant(e); } catch (const EvalFailure&) { return std::nullopt; }
      }
      const Symbol* s = lookup(e.text);
      if (!s) return std::nullopt;
      if (const Value* v = std::get_if<Value>(s)) return *v;
      return std::nullopt;
    });
    f.program = std::move(compiled.program);
    if (item.items.size() == 1 && item.items[0].kind == ast::Item::Kind::Block && item.items[0].keyword == "pigment") {
      // A pigment function: its pigment, read by the functions that call it.
      if (auto v = builder_.value_of(evaluate_block(item.items[0])))
        if (const auto* p = std::get_if<PigmentValue>(&*v))
          f.pigment = std::make_shared<const description::Pigment>(p->pigment);
    }
    if (!compiled.error.empty() || compiled.error_where.known())
      f.compile_error = std::make_shared<const FunctionValue::CompileError>(
          FunctionValue::CompileError{std::move(compiled.error), compiled.error_where});
    if (item.items.size() == 1 && item.items[0].kind == ast::Item::Kind::Block && item.items[0].keyword == "pattern")
      pattern_function(item.items[0], f);
    out.args.push_back(std::move(f));
    out.arg_where.push_back(item.where);
    // height_field's `function W, H { ... }`: the resolution follows the function.
    for (const auto& a : item.args) {
      out.args.push_back(eval(a));
      out.arg_where.push_back(a.where);
    }
    return out;
  }
  EItem out;
  out.kind = item.kind == ast::Item::Kind::Bracket ? EItem::Kind::Block : EItem::Kind::Block;
  out.keyword = item.kind == ast::Item::Kind::Bracket ? "[" : item.keyword;
  out.where = item.where;
  Collect inner;
  inner.literals = item.kind == ast::Item::Kind::Block && builder_.takes_list(item.keyword);
  run_items(item.items, inner);
  out.children = std::move(inner.items);
  return out;
}

Evaluator::Flow Evaluator::run_item(const ast::Item& item, Sink& sink) {
  switch (item.kind) {
    case ast::Item::Kind::Block:
    case ast::Item::Kind::Bracket:
      sink.take(evaluate_block(item));
      return Flow::Normal;
    case ast::Item::Kind::Keyword: {
      EItem out;
      out.kind = EItem::Kind::Keyword;
      out.keyword = item.keyword;
      out.where = item.where;
      out.after = item.after;
      out.found = item.found;
      std::vector<EItem> after;  // items a macro among the arguments gave
      for (const auto& a : item.args) {
        if (!after.empty()) {
          // Past a macro that gave items: the rest are items of their own.
          EItem v;
          v.kind = EItem::Kind::Value;
          v.where = a.where;
          v.args.push_back(eval(a));
          v.arg_where.push_back(a.where);
          after.push_back(std::move(v));
          continue;
        }
        // The object flags whose boolean is optional (POV-Ray's Allow_Float
        // after hollow, no_image, ...; no_shadow takes none in 3.7): a macro
        // right after one expands to items unless it gives a value
        // (meshcam_persp_demo.pov: `hollow no_shadow meshcam_placement(...)`).
        static const std::set<std::string> optional_flags = {"no_shadow", "hollow", "no_image", "no_reflection",
                                                             "no_radiosity", "double_illuminate", "sturm"};
        if ((!out.args.empty() || optional_flags.count(item.keyword)) && a.kind == ast::Expr::Kind::MacroCall) {
          // `translate y*R Point_At_Trans(B - A)` (shapes.inc): POV-Ray's
          // keyword takes its values, and the macro after them expands to
          // items of the enclosing block. A macro that gives one value is
          // an argument like any other.
          const Symbol* s = lookup(a.text);
          if (const MacroRef* m = s ? std::get_if<MacroRef>(s) : nullptr) {
            const MacroRef keep = *m;
            Collect expanded;
            invoke(*keep, a, expanded);
            if (expanded.items.size() == 1 && expanded.items[0].kind == EItem::Kind::Value) {
              out.args.push_back(std::move(expanded.items[0].args.front()));
              out.arg_where.push_back(a.where);
            } else if (expanded.items.empty()) {
              reporter_.fail(a.where, "macro '" + a.text + "' gave nothing where a value or an item was expected");
            } else {
              after = std::move(expanded.items);
            }
            continue;
          }
        }
        if (item.keyword == "matrix" && a.kind == ast::Expr::Kind::Vector && a.operands.size() == 12) {
          // `matrix <m00, ..., m32>`: the one 12-component "vector".
          double m[12];
          for (std::size_t i = 0; i < 12; ++i) m[i] = eval_float(a.operands[i], "a matrix value");
          out.args.push_back(TransformValue{pov_matrix(m)});
        } else {
          out.args.push_back(eval(a));
        }
        out.arg_where.push_back(a.where);
      }
      sink.take(std::move(out));
      for (auto& e : after) sink.take(std::move(e));
      return Flow::Normal;
    }
    case ast::Item::Kind::Value: {
      const ast::Expr& e = item.args.at(0);
      if (e.kind == ast::Expr::Kind::Vector && e.operands.size() > 5) {
        // `quartic { <35 coefficients> }`, `poly`, `polynomial`: a list
        // of floats, kept as a one-dimensional array.
        ArrayValue list;
        list.sizes = {static_cast<int>(e.operands.size())};
        list.data = std::make_shared<ArrayData>();
        for (const auto& c : e.operands) list.data->elements.emplace_back(Value{eval_float(c, "a coefficient")});
        EItem out;
        out.kind = EItem::Kind::Value;
        out.where = e.where;
        out.args.push_back(std::move(list));
        out.arg_where.push_back(e.where);
        sink.take(std::move(out));
        return Flow::Normal;
      }
      if (e.kind == ast::Expr::Kind::MacroCall) {
        // A macro used as a statement: its body's items join this list.
        const Symbol* s = lookup(e.text);
        if (!s) reporter_.fail(e.where, "undeclared identifier '" + e.text + "'");
        if (const MacroRef* m = std::get_if<MacroRef>(s)) {
          const MacroRef keep = *m;  // the body may redefine or #undef it
          invoke(*keep, e, sink);
          return Flow::Normal;
        }
      }
      if (e.kind == ast::Expr::Kind::Block) {
        sink.take(evaluate_block(*e.block));
        return Flow::Normal;
      }
      EItem out;
      out.kind = EItem::Kind::Value;
      out.where = e.where;
      out.args.push_back(eval(e));
      out.arg_where.push_back(e.where);
      sink.take(std::move(out));
      return Flow::Normal;
    }
    case ast::Item::Kind::Directive:
      return run_directive(*item.directive, sink);
    case ast::Item::Kind::Deferred:
      return run_deferred(*item.deferred, sink);
    case ast::Item::Kind::Literals: {
      const ast::LiteralRun& run = *item.literals;
      if (sink.keeps_literals()) {
        // A list block (vertex_vectors, ...): the run as the parser read it.
        EItem out;
        out.kind = EItem::Kind::Literals;
        out.where = item.where;
        out.literals = item.literals;
        sink.take(std::move(out));
        return Flow::Normal;
      }
      std::size_t k = 0;
      for (std::size_t i = 0; i < run.sizes.size(); ++i) {
        EItem out;
        out.kind = EItem::Kind::Value;
        out.where = {item.where.file, run.positions[i].first, run.positions[i].second};
        if (run.sizes[i] == 1) {
          out.args.push_back(run.numbers[k++]);
        } else {
          Vector v;
          v.size = run.sizes[i];
          for (int c = 0; c < v.size; ++c) v.c[static_cast<std::size_t>(c)] = run.numbers[k++];
          out.args.push_back(v);
        }
        out.arg_where.push_back(out.where);
        sink.take(std::move(out));
      }
      return Flow::Normal;
    }
  }
  return Flow::Normal;
}

bool Evaluator::truth(const ast::Expr& e) { return eval_float(e, "a condition") != 0.0; }

std::string Evaluator::eval_string(const ast::Expr& e, const char* what) {
  Value v = eval(e);
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  reporter_.fail(e.where, std::string("expected a string for ") + what + ", found " + type_name(v));
}

Evaluator::Flow Evaluator::run_directive(const ast::Directive& d, Sink& sink) {
  using K = ast::Directive::Kind;
  switch (d.kind) {
    case K::Declare:
    case K::Local: {
      const ast::Expr& rhs = d.exprs.at(0);
      Value value = rhs.kind == ast::Expr::Kind::Block ? block_value(*rhs.block) : eval(rhs);
      if (!d.indices.empty()) {
        assign_element(d, std::move(value));
        return Flow::Normal;
      }
      declare(d.name, std::move(value), d.kind == K::Local);
      return Flow::Normal;
    }
    case K::Undef:
      undefine(d.name);
      return Flow::Normal;
    case K::Include:
      include(d, sink);
      return Flow::Normal;
    case K::Version: {
      version_ = eval_float(d.exprs.at(0), "#version");
      version_given_ = true;
      version_where_ = d.where;
      return Flow::Normal;
    }
    case K::If:
    case K::Ifdef:
    case K::Ifndef: {
      const std::size_t c = chosen_clause(d);
      return c == kNoOffset ? Flow::Normal : run_items(d.clauses[c].items, sink);
    }
    case K::Switch: {
      // "The #switch, #case, #range and #break Directives" (3.3.2.5): the
      // first clause that matches runs, and on into the next ones until
      // #break.
      const std::size_t first = chosen_clause(d);
      for (std::size_t i = first; i < d.clauses.size(); ++i)
        if (run_items(d.clauses[i].items, sink) == Flow::Break) break;
      return Flow::Normal;
    }
    case K::Break:
      return Flow::Break;
    case K::While: {
      uint64_t n = 0;
      while (truth(d.exprs.at(0))) {
        check_parse_time(d.where);
        if (++n > options_.limits.loop_iterations)
          reporter_.fail(d.where, "#while loop ran more than " + std::to_string(options_.limits.loop_iterations) +
                                      " iterations");
        if (run_items(d.items, sink) == Flow::Break) break;
      }
      return Flow::Normal;
    }
    case K::For: {
      // "#for (Identifier, Start, End [, Step])" (3.3.2.6).
      const double start = eval_float(d.exprs.at(0), "#for");
      const double end = eval_float(d.exprs.at(1), "#for");
      const double step = d.exprs.size() > 2 ? eval_float(d.exprs[2], "#for") : 1.0;
      if (step == 0.0) reporter_.fail(d.exprs.at(2).where, "#for step must not be zero");
      uint64_t n = 0;
      double i = start;
      declare(d.name, Value{i}, true);
      while (true) {
        const Symbol* s = lookup(d.name);
        const Value* value = s ? std::get_if<Value>(s) : nullptr;
        const double* cur = value ? std::get_if<double>(value) : nullptr;
        i = cur ? *cur : i;
        if (step > 0 ? i > end + 1e-10 * std::abs(end) : i < end - 1e-10 * std::abs(end)) break;
        check_parse_time(d.where);
        if (++n > options_.limits.loop_iterations)
          reporter_.fail(d.where, "#for loop ran more than " + std::to_string(options_.limits.loop_iterations) +
                                      " iterations");
        if (run_items(d.items, sink) == Flow::Break) break;
        s = lookup(d.name);
        if (s && std::holds_alternative<Value>(*s))
          if (const double* now = std::get_if<double>(&std::get<Value>(*s))) i = *now;
        declare(d.name, Value{i + step}, true);
      }
      return Flow::Normal;
    }
    case K::Macro:
      declare(d.name, std::make_shared<const Macro>(Macro{d.name, d.params, d.body, d.where}), false);
      return Flow::Normal;
    case K::Debug:
      console(eval_string(d.exprs.at(0), "#debug"));
      return Flow::Normal;
    case K::Warning: {
      const std::string text = eval_string(d.exprs.at(0), "#warning");
      console(text);
      reporter_.warn(d.where, text);
      return Flow::Normal;
    }
    case K::Error:
      reporter_.fail(d.where, eval_string(d.exprs.at(0), "#error"));
    case K::Fopen: fopen(d); return Flow::Normal;
    case K::Fclose: fclose(d); return Flow::Normal;
    case K::Read: read(d); return Flow::Normal;
    case K::Write: write(d); return Flow::Normal;
    case K::Default: {
      ast::Item block;
      block.kind = ast::Item::Kind::Block;
      block.keyword = "#default";
      block.where = d.where;
      block.items = d.items;
      builder_.set_default(evaluate_block(block));
      return Flow::Normal;
    }
  }
  return Flow::Normal;
}

std::size_t Evaluator::chosen_clause(const ast::Directive& d) {
  using K = ast::Directive::Kind;
  switch (d.kind) {
    case K::If:
      for (std::size_t i = 0; i < d.clauses.size(); ++i)
        if (d.clauses[i].kind == ast::Clause::Kind::Else || truth(d.clauses[i].exprs.at(0))) return i;
      return kNoOffset;
    case K::Ifdef:
    case K::Ifndef: {
      bool defined = lookup(d.name) != nullptr;
      if (defined && !d.indices.empty()) {
        // #ifdef (A[i]): whether that element has a value.
        const Value* v = std::get_if<Value>(lookup(d.name));
        for (std::size_t k = 0; defined && k < d.indices.size();) {
          const auto* a = v ? std::get_if<ArrayValue>(v) : nullptr;
          if (!a || d.indices.size() - k < a->sizes.size()) { defined = false; break; }
          std::vector<double> idx;
          for (std::size_t j = 0; j < a->sizes.size(); ++j) idx.push_back(eval_float(d.indices[k + j], "an array index"));
          const auto& el = a->data->elements[flat_index(*a, idx, d.indices[k].where)];
          k += a->sizes.size();
          defined = el.has_value();
          v = defined ? &*el : nullptr;
        }
      }
      if ((d.kind == K::Ifdef) == defined) return 0;
      return d.clauses.size() > 1 ? 1 : kNoOffset;
    }
    case K::Switch: {
      const double v = eval_float(d.exprs.at(0), "#switch");
      for (std::size_t i = 0; i < d.clauses.size(); ++i) {
        const auto& c = d.clauses[i];
        if (c.kind == ast::Clause::Kind::Case) {
          if (std::abs(v - eval_float(c.exprs.at(0), "#case")) < 1e-10) return i;
        } else if (c.kind == ast::Clause::Kind::Range) {
          const double lo = eval_float(c.exprs.at(0), "#range"), hi = eval_float(c.exprs.at(1), "#range");
          if (v >= lo && v <= hi) return i;
        } else {
          return i;
        }
      }
      return d.clauses.size();
    }
    default:
      return kNoOffset;
  }
}

void Evaluator::include(const ast::Directive& d, Sink& sink) {
  const std::string name = eval_string(d.exprs.at(0), "#include");
  if (include_depth_ >= options_.limits.include_depth)
    reporter_.fail(d.where, "includes nested deeper than " + std::to_string(options_.limits.include_depth) +
                                " levels (does '" + name + "' include itself?)");
  // Files the scene wrote with #write are found in the output folder.
  std::vector<std::filesystem::path> library = options_.library_paths;
  if (!options_.output_folder.empty()) library.insert(library.begin(), options_.output_folder);
  const auto found = SourceFiles::find_include(name, folders_.empty() ? scene_folder_ : folders_.back(),
                                               scene_folder_, library);
  if (!found) reporter_.fail(d.exprs.at(0).where, "cannot open include file '" + name + "'");
  // A scene is data from anywhere: it may include from its own folder, the
  // library folders and the output folder, not from ../../etc or /home.
  {
    std::error_code ec;
    bool permitted = SourceFiles::inside_folder(*found, scene_folder_.empty() ? std::filesystem::current_path(ec) : scene_folder_);
    for (const auto& folder : library) permitted = permitted || SourceFiles::inside_folder(*found, folder);
    if (!permitted)
      reporter_.fail(d.exprs.at(0).where, "'" + name +
                                              "' is outside the scene's folder and the library folders; "
                                              "add its folder with +L to include it");
  }
  const std::string key = found->lexically_normal().string();
  int file;
  if (auto it = loaded_.find(key); it != loaded_.end()) {
    file = it->second;
  } else {
    auto text = SourceFiles::read(*found);
    if (!text) reporter_.fail(d.exprs.at(0).where, "cannot open include file '" + name + "'");
    file = files_.add(key, *found, std::move(*text));
    loaded_[key] = file;
  }
  const auto items = parse_span(file, 0, files_.at(file).text.size(), 1, 1);
  // An include file's #local identifiers are its own.
  reporter_.stack.push_back({"included from here", nullptr, "", &d.where});
  push_scope({});
  folders_.push_back(found->parent_path());
  ++include_depth_;
  run_items(*items, sink);
  --include_depth_;
  folders_.pop_back();
  pop_scope();
  reporter_.stack.pop_back();
}

void Evaluator::check_parse_time(const SourceLocation& where) {
  // Reading the clock at every loop pass cost a quarter of a tight
  // #while's time; every 1024th pass is still well under a millisecond.
  if ((++time_checks_ & 1023u) != 0) return;
  if (std::chrono::steady_clock::now() > deadline_) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", options_.limits.parse_seconds);
    reporter_.fail(where, std::string("parsing took longer than ") + seconds +
                              " s (raise the limit with --max-parse-seconds)");
  }
}

std::vector<Evaluator::MacroArgument> Evaluator::macro_arguments(const ast::Expr& call, std::size_t wanted,
                                                                  std::list<ast::Expr>& made) {
  std::vector<MacroArgument> out;
  out.reserve(call.operands.size());
  for (const ast::Expr& a : call.operands) out.push_back({&a, std::nullopt});
  if (out.size() >= wanted) return out;
  // POV-Ray reads each macro argument as a value of its own kind, and the
  // comma after it is optional (Parse_Comma): after an object a new
  // argument begins, so shapes.pov's `Align_Object(Center_Object(O, x) -y,
  // <0, 0, 0>)` has three. The grammar reads `Center_Object(O, x) -y` as
  // one sum; with too few arguments, a sum whose first term is a macro call
  // giving something other than a number is split after that term.
  std::vector<MacroArgument> split;
  for (const MacroArgument& arg : out) {
    const ast::Expr& a = *arg.expr;
    const bool candidate = split.size() + (out.size() - (&arg - out.data())) < wanted &&
                           a.kind == ast::Expr::Kind::Binary && !a.operators.empty() &&
                           a.operands.front().kind == ast::Expr::Kind::MacroCall &&
                           (a.operators.front() == "+" || a.operators.front() == "-");
    if (!candidate) {
      split.push_back(arg);
      continue;
    }
    Value first = eval(a.operands.front());
    if (std::holds_alternative<double>(first) || std::holds_alternative<Vector>(first) ||
        std::holds_alternative<Color5>(first) || std::holds_alternative<std::string>(first)) {
      // A number after all: the sum is one argument (evaluated again with it).
      split.push_back(arg);
      continue;
    }
    split.push_back({&a.operands.front(), std::move(first)});
    // The rest of the sum, its first operator now a sign.
    ast::Expr lead = a.operands[1];
    if (a.operators.front() == "-") {
      ast::Expr negated;
      negated.kind = ast::Expr::Kind::Unary;
      negated.text = "-";
      negated.where = lead.where;
      negated.operands.push_back(std::move(lead));
      lead = std::move(negated);
    }
    if (a.operands.size() == 2) {
      made.push_back(std::move(lead));
    } else {
      ast::Expr rest;
      rest.kind = ast::Expr::Kind::Binary;
      rest.where = lead.where;
      rest.operands.push_back(std::move(lead));
      rest.operands.insert(rest.operands.end(), a.operands.begin() + 2, a.operands.end());
      rest.operators.assign(a.operators.begin() + 1, a.operators.end());
      made.push_back(std::move(rest));
    }
    split.push_back({&made.back(), std::nullopt});
  }
  return split;
}

void Evaluator::invoke(const Macro& m, const ast::Expr& call, Sink& sink) {
  check_parse_time(call.where);
  std::list<ast::Expr> made;
  std::vector<MacroArgument> args = macro_arguments(call, m.params.size(), made);
  if (args.size() != m.params.size())
    reporter_.fail(call.where, "macro '" + m.name + "' takes " + std::to_string(m.params.size()) +
                                   " parameter(s), " + std::to_string(args.size()) + " given");
  if (macro_depth_ >= options_.limits.macro_depth)
    reporter_.fail(call.where, "macros nested deeper than " + std::to_string(options_.limits.macro_depth) +
                                   " calls (runaway recursion in '" + m.name + "'?)");
  std::unordered_map<std::string, Symbol> params;
  for (std::size_t i = 0; i < m.params.size(); ++i) {
    const ast::Expr& a = *args[i].expr;
    if (args[i].value) {
      params[m.params[i]] = std::move(*args[i].value);
    } else if (a.kind == ast::Expr::Kind::Block) {
      params[m.params[i]] = block_value(*a.block);
    } else if (a.kind == ast::Expr::Kind::Identifier && function_frames_.empty()) {
      // An identifier argument is passed by reference.
      const auto [scope, n] = resolve(a.text);
      if (scope == std::string::npos) reporter_.fail(a.where, "undeclared identifier '" + a.text + "'");
      if (!std::holds_alternative<Value>(scopes_[scope].at(n)))
        reporter_.fail(a.where, "macro '" + a.text + "' cannot be passed as a parameter");
      params[m.params[i]] = Ref{scope, n};
    } else {
      params[m.params[i]] = eval(a);
    }
  }
  const auto body = parse_span(m.body.file, m.body.begin, m.body.end, m.body.line, m.body.column);
  reporter_.stack.push_back({"in macro '", &m.name, "' called from here", &call.where});
  push_scope(std::move(params));
  ++macro_depth_;
  run_items(*body, sink);
  --macro_depth_;
  pop_scope();
  reporter_.stack.pop_back();
}

Value Evaluator::block_value(const ast::Item& block) {
  if (block.kind == ast::Item::Kind::Directive) {
    // `#declare X = #include "file"` / `= #if (...) ... #end`: the one item
    // the directive gives.
    Collect out;
    run_directive(*block.directive, out);
    if (out.items.size() != 1)
      reporter_.fail(block.where, "the directive after '=' gave " + std::to_string(out.items.size()) +
                                      " items; expected one value");
    EItem& item = out.items.front();
    if (item.kind == EItem::Kind::Value) return std::move(item.args.front());
    if (item.kind == EItem::Kind::Block)
      if (auto v = builder_.value_of(item)) return std::move(*v);
    reporter_.fail(item.where, "'" + item.keyword + "' is not a value");
  }
  if (block.keyword == "#layered") {
    // A layered texture: the last written lies on top, each earlier one
    // beneath it (POV-Ray's Link_Textures); description::Texture keeps the
    // lower layers in `layers`, top first.
    std::vector<Value> values;
    for (const auto& layer : block.items) values.push_back(block_value(layer));
    if (values.empty()) reporter_.fail(block.where, "a layered texture needs a texture");
    auto* top = std::get_if<TextureValue>(&values.back());
    if (!top) return std::move(values.back());
    // POV-Ray's Link_Textures: no layer over a patterned texture, and a
    // patterned texture over none.
    for (std::size_t i = 0; i + 1 < values.size(); ++i) {
      const auto* below = std::get_if<TextureValue>(&values[i]);
      const auto* above = std::get_if<TextureValue>(&values[i + 1]);
      if (below && below->texture->patterned())
        reporter_.fail(block.items[i + 1].where, "cannot layer over a patterned texture");
      if (above && above->texture->patterned())
        reporter_.fail(block.items[i + 1].where, "cannot layer a patterned texture over another");
    }
    for (std::size_t i = values.size() - 1; i-- > 0;) {
      auto* below = std::get_if<TextureValue>(&values[i]);
      if (!below) reporter_.fail(block.where, "every layer of a layered texture must be a texture");
      description::Texture t = below->texture;
      std::vector<description::Texture> rest = std::move(t.layers);
      t.layers.clear();
      description::Texture& layered = top->texture.edit();
      layered.layers.push_back(std::move(t));
      for (auto& r : rest) layered.layers.push_back(std::move(r));
    }
    return std::move(values.back());
  }
  EItem e = evaluate_block(block);
  auto v = builder_.value_of(e);
  if (!v) reporter_.fail(block.where, "'" + block.keyword + "' is not a value");
  return std::move(*v);
}

Value Evaluator::macro_value(const Macro& m, const ast::Expr& call) {
  Collect out;
  invoke(m, call, out);
  if (out.items.size() == 1) {
    EItem& item = out.items.front();
    if (item.kind == EItem::Kind::Value) return std::move(item.args.front());
    if (item.kind == EItem::Kind::Block)
      if (auto v = builder_.value_of(item)) return std::move(*v);
    if (item.kind == EItem::Kind::Keyword && item.args.empty()) {
      // A macro that gives a bare keyword (`#macro M() x #end` is a value,
      // but `ambient` is not): an error below.
    }
  }
  reporter_.fail(call.where, "macro '" + m.name + "' used as a value gave " + std::to_string(out.items.size()) +
                                 " items; expected one value");
}

}  // namespace vermeer::lang
