#include "evaluator.hpp"

#include "parser.hpp"
#include "transforms.hpp"

#include <cmath>
#include <iostream>

namespace vermeer::lang {

struct Evaluator::Collect : Sink {
  std::vector<EItem> items;
  void take(EItem&& item) override { items.push_back(std::move(item)); }
};

struct Evaluator::TopLevel : Sink {
  SceneBuilder& builder;
  explicit TopLevel(SceneBuilder& b) : builder(b) {}
  void take(EItem&& item) override { builder.add(item); }
};

Evaluator::Evaluator(const LoadOptions& options, SourceFiles& files, const KeywordTable& keywords,
                     Reporter& reporter, SceneBuilder& builder)
    : options_(options), files_(files), keywords_(keywords), reporter_(reporter), builder_(builder) {
  scopes_.emplace_back();
  // Declare=NAME=FLOAT options come before the scene (POV-Ray 3.7
  // documentation, "Declare=IDENTIFIER=FLOAT").
  for (const auto& [name, value] : options.declares) scopes_[0][name] = Value{value};
}

void Evaluator::run_scene(int file) {
  const SourceFile& f = files_.at(file);
  scene_folder_ = f.path.empty() ? std::filesystem::path{} : f.path.parent_path();
  folders_.push_back(scene_folder_);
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
    parsed_[key] = items;
    return items;
  } catch (const ParseFailure& e) {
    reporter_.fail(e.where, e.message);
  }
}

const Symbol* Evaluator::lookup(const std::string& name) const {
  for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
    if (auto found = it->find(name); found != it->end()) return &found->second;
  return nullptr;
}

void Evaluator::declare(const std::string& name, Symbol value, bool local) {
  // #declare makes a global identifier, #local one of the current macro or
  // include file ("#declare vs. #local", 3.3.2.2).
  (local ? scopes_.back() : scopes_.front())[name] = std::move(value);
  if (!local) {
    // A #declare of a name that an enclosing scope holds locally updates
    // nothing there; make the new value visible by dropping the shadow only
    // in the innermost scopes that are not local declarations. POV-Ray
    // keeps the local, and so do we: nothing to do.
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

EItem Evaluator::evaluate_block(const ast::Item& item) {
  EItem out;
  out.kind = item.kind == ast::Item::Kind::Bracket ? EItem::Kind::Block : EItem::Kind::Block;
  out.keyword = item.kind == ast::Item::Kind::Bracket ? "[" : item.keyword;
  out.where = item.where;
  Collect inner;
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
      for (const auto& a : item.args) {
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
      return Flow::Normal;
    }
    case ast::Item::Kind::Value: {
      const ast::Expr& e = item.args.at(0);
      if (e.kind == ast::Expr::Kind::MacroCall) {
        // A macro used as a statement: its body's items join this list.
        const Symbol* s = lookup(e.text);
        if (!s) reporter_.fail(e.where, "undeclared identifier '" + e.text + "'");
        if (const Macro* m = std::get_if<Macro>(s)) {
          invoke(*m, e, sink);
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
      Value value;
      if (rhs.kind == ast::Expr::Kind::Block) {
        EItem block = evaluate_block(*rhs.block);
        auto v = builder_.value_of(block);
        if (!v) return Flow::Normal;  // warned: not rendered yet
        value = std::move(*v);
      } else if (rhs.kind == ast::Expr::Kind::Identifier) {
        // `#declare M2 = M1` copies a macro too? POV-Ray does not allow it;
        // values only.
        value = eval(rhs);
      } else {
        value = eval(rhs);
      }
      declare(d.name, std::move(value), d.kind == K::Local);
      return Flow::Normal;
    }
    case K::Undef:
      for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it)
        if (it->erase(d.name)) break;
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
      for (const auto& c : d.clauses)
        if (c.kind == ast::Clause::Kind::Else || truth(c.exprs.at(0))) return run_items(c.items, sink);
      return Flow::Normal;
    case K::Ifdef:
    case K::Ifndef: {
      const bool defined = lookup(d.name) != nullptr;
      const bool take = (d.kind == K::Ifdef) == defined;
      if (take) return run_items(d.clauses.at(0).items, sink);
      if (d.clauses.size() > 1) return run_items(d.clauses[1].items, sink);
      return Flow::Normal;
    }
    case K::Switch: {
      // "The #switch, #case, #range and #break Directives" (3.3.2.5): the
      // first clause that matches runs, and on into the next ones until
      // #break.
      const double v = eval_float(d.exprs.at(0), "#switch");
      std::size_t first = d.clauses.size();
      for (std::size_t i = 0; i < d.clauses.size() && first == d.clauses.size(); ++i) {
        const auto& c = d.clauses[i];
        if (c.kind == ast::Clause::Kind::Case) {
          if (std::abs(v - eval_float(c.exprs.at(0), "#case")) < 1e-10) first = i;
        } else if (c.kind == ast::Clause::Kind::Range) {
          const double lo = eval_float(c.exprs.at(0), "#range"), hi = eval_float(c.exprs.at(1), "#range");
          if (v >= lo && v <= hi) first = i;
        } else {
          first = i;
        }
      }
      for (std::size_t i = first; i < d.clauses.size(); ++i)
        if (run_items(d.clauses[i].items, sink) == Flow::Break) break;
      return Flow::Normal;
    }
    case K::Break:
      return Flow::Break;
    case K::While: {
      uint64_t n = 0;
      while (truth(d.exprs.at(0))) {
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
        const double* cur = s ? std::get_if<double>(&std::get<Value>(*s)) : nullptr;
        if (s && !std::holds_alternative<Value>(*s)) cur = nullptr;
        i = cur ? *cur : i;
        if (step > 0 ? i > end + 1e-10 * std::abs(end) : i < end - 1e-10 * std::abs(end)) break;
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
      declare(d.name, Macro{d.name, d.params, d.body, d.where}, false);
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

void Evaluator::include(const ast::Directive& d, Sink& sink) {
  const std::string name = eval_string(d.exprs.at(0), "#include");
  if (include_depth_ >= options_.limits.include_depth)
    reporter_.fail(d.where, "includes nested deeper than " + std::to_string(options_.limits.include_depth) +
                                " levels (does '" + name + "' include itself?)");
  const auto found = SourceFiles::find_include(name, folders_.empty() ? scene_folder_ : folders_.back(),
                                               scene_folder_, options_.library_paths);
  if (!found) reporter_.fail(d.exprs.at(0).where, "cannot open include file '" + name + "'");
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
  reporter_.stack.push_back({"included from here", d.where});
  scopes_.emplace_back();
  folders_.push_back(found->parent_path());
  ++include_depth_;
  run_items(*items, sink);
  --include_depth_;
  folders_.pop_back();
  scopes_.pop_back();
  reporter_.stack.pop_back();
}

void Evaluator::invoke(const Macro& m, const ast::Expr& call, Sink& sink) {
  if (call.operands.size() != m.params.size())
    reporter_.fail(call.where, "macro '" + m.name + "' takes " + std::to_string(m.params.size()) +
                                   " parameter(s), " + std::to_string(call.operands.size()) + " given");
  if (macro_depth_ >= options_.limits.macro_depth)
    reporter_.fail(call.where, "macros nested deeper than " + std::to_string(options_.limits.macro_depth) +
                                   " calls (runaway recursion in '" + m.name + "'?)");
  std::unordered_map<std::string, Symbol> params;
  for (std::size_t i = 0; i < m.params.size(); ++i) {
    const ast::Expr& a = call.operands[i];
    if (a.kind == ast::Expr::Kind::Block) {
      EItem block = evaluate_block(*a.block);
      auto v = builder_.value_of(block);
      if (!v) reporter_.fail(a.where, "'" + a.block->keyword + "' cannot be passed to a macro");
      params[m.params[i]] = std::move(*v);
    } else {
      params[m.params[i]] = eval(a);
    }
  }
  const auto body = parse_span(m.body.file, m.body.begin, m.body.end, m.body.line, m.body.column);
  reporter_.stack.push_back({"in macro '" + m.name + "' called from here", call.where});
  scopes_.push_back(std::move(params));
  ++macro_depth_;
  run_items(*body, sink);
  --macro_depth_;
  scopes_.pop_back();
  reporter_.stack.pop_back();
}

Value Evaluator::macro_value(const Macro& m, const ast::Expr& call) {
  Collect out;
  invoke(m, call, out);
  if (out.items.size() == 1) {
    EItem& item = out.items.front();
    if (item.kind == EItem::Kind::Value) return std::move(item.args.front());
    if (item.kind == EItem::Kind::Block)
      if (auto v = builder_.value_of(item)) return std::move(*v);
  }
  reporter_.fail(call.where, "macro '" + m.name + "' used as a value gave " + std::to_string(out.items.size()) +
                                 " items; expected one value");
}

}  // namespace vermeer::lang
