// Arrays, user functions and splines: the values that are indexed or
// called (POV-Ray 3.7 documentation, "Array Identifiers", "User-Defined
// Functions", "Splines").

#include "evaluator.hpp"
#include "splines.hpp"

#include <cmath>

namespace vermeer::lang {
namespace {

}  // namespace

Value Evaluator::array_expression(const ast::Expr& e) {
  ArrayValue a;
  double total = 1;
  for (const auto& d : e.operands) {
    const double n = eval_float(d, "an array size");
    if (n < 1 || n != std::floor(n)) reporter_.fail(d.where, "an array size must be a whole number of at least 1");
    total *= n;
    if (total > static_cast<double>(options_.limits.elements))
      reporter_.fail(d.where, "an array of more than " + std::to_string(options_.limits.elements) +
                                  " elements (raise the limit with --max-elements)");
    a.sizes.push_back(static_cast<int>(n));
  }
  a.data = std::make_shared<ArrayData>();
  a.data->elements.resize(static_cast<std::size_t>(total));
  if (e.has_init) fill_array(e.elements.at(0), a, 0, 0);
  return a;
}

void Evaluator::fill_array(const ast::Expr& init, ArrayValue& a, std::size_t dim, std::size_t offset) {
  const auto size = static_cast<std::size_t>(a.sizes[dim]);
  if (init.kind != ast::Expr::Kind::ArrayInit)
    reporter_.fail(init.where, "expected '{' for dimension " + std::to_string(dim + 1) + " of the array");
  if (init.elements.size() != size)
    reporter_.fail(init.where, "array dimension " + std::to_string(dim + 1) + " has " + std::to_string(size) +
                                   " elements; the initialiser gives " + std::to_string(init.elements.size()));
  std::size_t stride = 1;
  for (std::size_t d = dim + 1; d < a.sizes.size(); ++d) stride *= static_cast<std::size_t>(a.sizes[d]);
  for (std::size_t i = 0; i < size; ++i) {
    const ast::Expr& el = init.elements[i];
    if (dim + 1 < a.sizes.size()) {
      fill_array(el, a, dim + 1, offset + i * stride);
      continue;
    }
    if (el.kind == ast::Expr::Kind::ArrayInit)
      reporter_.fail(el.where, "too many '{' in the array initialiser");
    a.data->elements[offset + i] = el.kind == ast::Expr::Kind::Block ? block_value(*el.block) : eval(el);
  }
}

std::size_t Evaluator::flat_index(const ArrayValue& a, const std::vector<double>& indices, const SourceLocation& where) {
  std::size_t flat = 0;
  for (std::size_t d = 0; d < indices.size(); ++d) {
    // POV-Ray truncates an index to an integer.
    const double i = std::trunc(indices[d]);
    if (i < 0 || i >= a.sizes[d])
      reporter_.fail(where, "array index " + std::to_string(static_cast<long long>(i)) + " is out of range (size " +
                                std::to_string(a.sizes[d]) + ")");
    flat = flat * static_cast<std::size_t>(a.sizes[d]) + static_cast<std::size_t>(i);
  }
  return flat;
}

Value Evaluator::index_expression(const ast::Expr& e) {
  std::vector<const ast::Expr*> chain;
  const ast::Expr* base = &e;
  while (base->kind == ast::Expr::Kind::Index) {
    chain.push_back(&base->operands.at(1));
    base = &base->operands.at(0);
  }
  std::vector<const ast::Expr*> index_exprs(chain.rbegin(), chain.rend());
  Value v = eval(*base);
  std::size_t next = 0;
  while (next < index_exprs.size()) {
    const auto* a = std::get_if<ArrayValue>(&v);
    if (!a) reporter_.fail(index_exprs[next]->where, "'[...]' needs an array, found " + type_name(v));
    const std::size_t take = std::min(a->sizes.size(), index_exprs.size() - next);
    std::vector<double> indices;
    for (std::size_t i = 0; i < take; ++i) indices.push_back(eval_float(*index_exprs[next + i], "an array index"));
    const SourceLocation& where = index_exprs[next]->where;
    if (take < a->sizes.size()) {
      // A[i] of a two-dimensional array: the row, as an array.
      std::vector<double> full = indices;
      full.resize(a->sizes.size(), 0.0);
      const std::size_t first = flat_index(*a, full, where);
      ArrayValue row;
      row.sizes.assign(a->sizes.begin() + static_cast<long>(take), a->sizes.end());
      std::size_t count = 1;
      for (int s : row.sizes) count *= static_cast<std::size_t>(s);
      row.data = std::make_shared<ArrayData>();
      row.data->elements.assign(a->data->elements.begin() + static_cast<long>(first),
                                a->data->elements.begin() + static_cast<long>(first + count));
      return row;
    }
    const auto& element = a->data->elements[flat_index(*a, indices, where)];
    if (!element) reporter_.fail(where, "this array element has no value yet");
    Value copy = *element;
    v = std::move(copy);
    next += take;
  }
  return v;
}

void Evaluator::assign_element(const ast::Directive& d, Value value) {
  const auto [scope, n] = resolve(d.name);
  if (scope == std::string::npos) reporter_.fail(d.where, "undeclared array '" + d.name + "'");
  Symbol& s = scopes_[scope].at(n);
  Value* target = std::get_if<Value>(&s);
  std::size_t next = 0;
  while (true) {
    auto* a = target ? std::get_if<ArrayValue>(target) : nullptr;
    if (!a) reporter_.fail(d.indices[next].where, "'" + d.name + "' is not an array");
    const std::size_t take = a->sizes.size();
    if (d.indices.size() - next < take)
      reporter_.fail(d.where, "'" + d.name + "' has " + std::to_string(take) + " dimensions; give an index for each");
    std::vector<double> indices;
    for (std::size_t i = 0; i < take; ++i) indices.push_back(eval_float(d.indices[next + i], "an array index"));
    const std::size_t flat = flat_index(*a, indices, d.indices[next].where);
    // Copy on write: another identifier may share these elements.
    if (a->data.use_count() > 1) a->data = std::make_shared<ArrayData>(*a->data);
    auto& element = a->data->elements[flat];
    next += take;
    if (next == d.indices.size()) {
      element = std::move(value);
      return;
    }
    if (!element) reporter_.fail(d.indices[next].where, "this array element has no value yet");
    target = &*element;
  }
}

Value Evaluator::call_value(const Value& v, const ast::Expr& call) {
  if (const auto* f = std::get_if<FunctionValue>(&v)) return call_function(*f, call);
  if (const auto* s = std::get_if<SplineValue>(&v)) return call_spline(*s, call);
  reporter_.fail(call.where, "'" + call.text + "' is " + type_name(v) + ", not a macro, function or spline");
}

Value Evaluator::call_function(const FunctionValue& f, const ast::Expr& call) {
  static const std::vector<std::string> xyz = {"x", "y", "z"};
  static const std::vector<std::string> t = {"t"};
  const ast::ItemList& body = f.body->items;
  const bool spline_body = body.size() == 1 && body[0].kind == ast::Item::Kind::Block && body[0].keyword == "spline";
  const bool transform_body = body.size() == 1 && body[0].kind == ast::Item::Kind::Block && body[0].keyword == "transform";
  // Internal and pattern functions run their compiled program, as they do
  // while rendering (functions.inc's f_noise3d; math.inc's vGradient of a
  // pattern function); the program knows their parameters.
  const bool internal_body = body.size() == 1 && body[0].kind == ast::Item::Kind::Value && body[0].args.size() == 1 &&
                             body[0].args[0].kind == ast::Expr::Kind::Call && body[0].args[0].text == "internal";
  const bool runs_program = f.program && (internal_body || !f.program->pigment_reads.empty());
  // A spline function takes the spline's parameter ("User-Defined
  // Functions": function { spline { ... } }).
  const auto& params = runs_program ? f.program->parameters : !f.params.empty() ? f.params : spline_body ? t : xyz;
  if (call.operands.size() != params.size())
    reporter_.fail(call.where, "function '" + call.text + "' takes " + std::to_string(params.size()) +
                                   " parameter(s), " + std::to_string(call.operands.size()) + " given");
  std::unordered_map<std::string, double> frame;
  if (f.pigment && params.size() == 3) return call_pigment(f, call);
  if (runs_program) {
    std::vector<double> values;
    for (const auto& a : call.operands) values.push_back(eval_float(a, "a function argument"));
    return call_program(f, values, call);
  }
  for (std::size_t i = 0; i < params.size(); ++i) frame[params[i]] = eval_float(call.operands[i], "a function argument");
  if (spline_body || transform_body) {
    const Value v = block_value(body[0]);
    if (const auto* sp = std::get_if<SplineValue>(&v)) {
      Vector r = spline_at(*sp, frame.at(params[0]));
      if (r.size == 1) return r.c[0];
      return r;
    }
    if (const auto* tr = std::get_if<TransformValue>(&v)) {
      // function { transform {...} }: the point <x, y, z> transformed.
      const Vec4 p = *tr->matrix * Vec4(frame.at(params[0]), frame.at(params[1]), frame.at(params[2]), 1.0);
      Vector r;
      r.size = 3;
      r.c = {p.x, p.y, p.z, 0, 0};
      return r;
    }
  }
  if (body.size() != 1 || body[0].kind != ast::Item::Kind::Value) {
    const std::string what = body.empty() ? "an empty function" : "a '" + body[0].keyword + "' function";
    reporter_.fail(call.where, what + " is evaluated only while rendering; it cannot be called here");
  }
  if (macro_depth_ >= options_.limits.macro_depth)
    reporter_.fail(call.where, "functions nested deeper than " + std::to_string(options_.limits.macro_depth) + " calls");
  reporter_.stack.push_back({"in function '", &call.text, "' called from here", &call.where});
  function_frames_.push_back(std::move(frame));
  ++macro_depth_;
  Value r = eval(body[0].args.at(0));
  --macro_depth_;
  function_frames_.pop_back();
  reporter_.stack.pop_back();
  return r;
}

double Evaluator::call_program(const FunctionValue& f, const std::vector<double>& args, const ast::Expr& call) {
  const description::GlobalSettings& globals = builder_.globals();
  auto& [compiled, bound] = bound_programs_[f.program.get()];
  if (!bound || bound->noise_generator != globals.noise_generator) {
    compiled = f.program;
    if (!f.program->pigment_reads.empty()) {
      bound = options_.geometry ? options_.geometry->bind_function(f.program, globals) : nullptr;
      if (!bound)
        reporter_.fail(call.where, "function '" + call.text + "' reads a pattern or pigment: calling it while parsing "
                                   "needs the renderer's pigments, which this load was not given");
    } else {
      auto copy = std::make_shared<Function>(*f.program);
      copy->noise_generator = globals.noise_generator;
      bound = std::move(copy);
    }
  }
  if (static_cast<int>(args.size()) != bound->arity())
    reporter_.fail(call.where, "function '" + call.text + "' takes " + std::to_string(bound->arity()) + " argument(s), " +
                                   std::to_string(args.size()) + " given");
  return (*bound)(args.data());
}

Value Evaluator::call_pigment(const FunctionValue& f, const ast::Expr& call) {
  // POV-Ray 3.7 "User-Defined Functions": a pigment function gives a
  // colour; called while parsing, it is Compute_Pigment's colour at the
  // point (fnintern.cpp's f_pigment), all five components. The renderer's
  // pigments compute it, as while rendering: one read per component, bound
  // once per pigment and noise generator.
  double point[3];
  for (std::size_t i = 0; i < 3; ++i) point[i] = eval_float(call.operands[i], "a function argument");
  const description::GlobalSettings& globals = builder_.globals();
  FunctionRef& bound = bound_pigments_[f.pigment.get()];
  if (!bound || bound->noise_generator != globals.noise_generator) {
    auto reads = std::make_shared<Function>();
    reads->parameters = {"x", "y", "z"};
    reads->where = f.body->where;
    reads->code = {{FunctionOpCode::Argument, 0}, {FunctionOpCode::Argument, 1}, {FunctionOpCode::Argument, 2},
                   {FunctionOpCode::Read, 0}};
    for (auto c : {FunctionPigmentRead::Red, FunctionPigmentRead::Green, FunctionPigmentRead::Blue,
                   FunctionPigmentRead::Filter, FunctionPigmentRead::Transmit})
      reads->pigment_reads.push_back({f.pigment, c});
    bound = options_.geometry ? options_.geometry->bind_function(reads, globals) : nullptr;
    if (!bound || bound->sources.size() != 5)
      reporter_.fail(call.where, "pigment function '" + call.text + "' called while parsing needs the renderer's "
                                 "pigments, which this load was not given");
  }
  Vector colour;
  colour.size = 5;
  for (std::size_t k = 0; k < 5; ++k)
    colour.c[k] = bound->sources[k] ? (*bound->sources[k])(point[0], point[1], point[2]) : 0.0;
  return colour;
}

Value Evaluator::call_spline(const SplineValue& s, const ast::Expr& call) {
  // S(t) or S(t, type): the second form evaluates with another
  // interpolation ("Splines": spline_identifier(float [, spline_type])).
  if (call.operands.empty() || call.operands.size() > 2)
    reporter_.fail(call.where, "spline '" + call.text + "' takes a parameter");
  const double t = eval_float(call.operands[0], "a spline parameter");
  SplineValue use = s;
  if (call.operands.size() == 2) {
    const ast::Expr& k = call.operands[1];
    if (k.kind != ast::Expr::Kind::Identifier) reporter_.fail(k.where, "expected a spline type");
    use.type = k.text;
  }
  if (s.points.empty()) reporter_.fail(call.where, "spline '" + call.text + "' has no points");
  Vector v = spline_at(use, t);
  if (v.size == 1) return v.c[0];
  return v;
}

}  // namespace vermeer::lang

namespace vermeer::lang {

Value Evaluator::geometry_query(const ast::Expr& e) {
  // trace(Object, Origin, Direction [, Normal]), inside(Object, Point),
  // min_extent(Object), max_extent(Object) ("Vector Functions").
  const std::string& f = e.text;
  const auto& args = e.operands;
  const std::size_t want = f == "trace" ? 3 : f == "inside" ? 2 : 1;
  if (args.size() != want && !(f == "trace" && args.size() == 4))
    reporter_.fail(e.where, "'" + f + "' takes " + std::to_string(want) + " argument(s), " +
                                std::to_string(args.size()) + " given");
  const Value ov = args[0].kind == ast::Expr::Kind::Block ? block_value(*args[0].block) : eval(args[0]);
  const auto* o = std::get_if<ObjectValue>(&ov);
  if (!o) reporter_.fail(args[0].where, "'" + f + "' needs an object, found " + type_name(ov));
  if (!options_.geometry)
    reporter_.fail(e.where, "'" + f + "' needs the renderer's geometry, which this load was not given");
  std::vector<description::Object> parts;
  for (const auto& p : o->parts) parts.push_back(p.object);
  auto vec3 = [&](std::size_t i) {
    Value v = eval(args[i]);
    Vec3 out;
    if (!to_vec3(v, out)) reporter_.fail(args[i].where, "'" + f + "' needs a vector, found " + type_name(v));
    return out;
  };
  auto vector3 = [](const Vec3& v) {
    Vector out;
    out.size = 3;
    out.c = {v.x, v.y, v.z, 0, 0};
    return Value{out};
  };
  // The renderer may reject an object (a plugin's parameter check): its
  // message, at this call.
  auto guarded = [&](auto&& query) {
    try {
      return query();
    } catch (const EvalFailure&) {
      throw;
    } catch (const std::exception& x) {
      reporter_.fail(e.where, "'" + f + "': " + x.what());
    }
  };
  if (f == "inside") {
    const Vec3 p = vec3(1);
    return guarded([&] { return options_.geometry->inside(parts, p); }) ? 1.0 : 0.0;
  }
  if (f == "min_extent" || f == "max_extent") {
    const auto [lo, hi] = guarded([&] { return options_.geometry->bounds(parts); });
    return vector3(f == "min_extent" ? lo : hi);
  }
  const Vec3 origin = vec3(1), direction = vec3(2);
  const auto hit = guarded([&] { return options_.geometry->trace(parts, origin, direction); });
  // A miss gives <0,0,0> and a zero normal.
  const GeometryHit h = hit ? *hit : GeometryHit{};
  if (args.size() == 4) {
    if (args[3].kind != ast::Expr::Kind::Identifier)
      reporter_.fail(args[3].where, "expected an identifier to receive the normal in 'trace'");
    declare(args[3].text, vector3(h.normal), false);
  }
  return vector3(h.point);
}

}  // namespace vermeer::lang
