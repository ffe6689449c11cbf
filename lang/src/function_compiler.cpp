#include "function_compiler.hpp"

#include <cmath>
#include <map>

namespace vermeer::lang {
namespace {

using Op = FunctionOp;
using C = FunctionOpCode;

/// Thrown inside the compiler; turned into CompiledFunction::error.
struct CompileError {
  std::string message;
  SourceLocation where;
};

/// A compiled expression: code that leaves one value on the stack.
struct Code {
  std::vector<Op> ops;
  std::vector<double> constants;
  std::vector<FunctionPigmentRead> reads;  ///< what each Read op reads

  void constant(double v) {
    ops.push_back({C::Constant, static_cast<std::int32_t>(constants.size())});
    constants.push_back(v);
  }
  void read(FunctionPigmentRead r) {
    ops.push_back({C::Read, static_cast<std::int32_t>(reads.size())});
    reads.push_back(std::move(r));
  }
  void append(const Code& other) {
    const auto base = static_cast<std::int32_t>(constants.size());
    const auto read_base = static_cast<std::int32_t>(reads.size());
    for (Op op : other.ops) {
      if (op.code == C::Constant) op.index += base;
      if (op.code == C::Read) op.index += read_base;
      ops.push_back(op);
    }
    constants.insert(constants.end(), other.constants.begin(), other.constants.end());
    reads.insert(reads.end(), other.reads.begin(), other.reads.end());
  }
  void op(C code, std::int32_t index = 0) { ops.push_back({code, index}); }
};

const std::map<std::string, C>& unary_builtins() {
  static const std::map<std::string, C> m = {
      {"abs", C::Abs},     {"sqr", C::Sqr},       {"sqrt", C::Sqrt},     {"sin", C::Sin},     {"cos", C::Cos},
      {"tan", C::Tan},     {"asin", C::Asin},     {"acos", C::Acos},     {"atan", C::Atan},   {"sinh", C::Sinh},
      {"cosh", C::Cosh},   {"tanh", C::Tanh},     {"asinh", C::Asinh},   {"acosh", C::Acosh}, {"atanh", C::Atanh},
      {"exp", C::Exp},     {"ln", C::Ln},         {"log", C::Log10},     {"floor", C::Floor}, {"ceil", C::Ceil},
      {"int", C::Trunc},   {"radians", C::Radians}, {"degrees", C::Degrees}};
  return m;
}
const std::map<std::string, C>& binary_builtins() {
  static const std::map<std::string, C> m = {
      {"atan2", C::Atan2}, {"pow", C::Power}, {"mod", C::Mod}, {"div", C::IntDiv}};
  return m;
}
const std::map<std::string, C>& operators() {
  static const std::map<std::string, C> m = {
      {"+", C::Add},       {"-", C::Subtract},     {"*", C::Multiply}, {"/", C::Divide},
      {"<", C::Less},      {"<=", C::LessEqual},   {">", C::Greater},  {">=", C::GreaterEqual},
      {"=", C::Equal},     {"!=", C::NotEqual},    {"&", C::And},      {"|", C::Or}};
  return m;
}

class Compiler {
 public:
  Compiler(const std::vector<std::string>& params, const FunctionLookup& lookup) : params_(params), lookup_(lookup) {}

  Code expr(const ast::Expr& e) {
    using K = ast::Expr::Kind;
    Code out;
    switch (e.kind) {
      case K::Number: out.constant(e.number); return out;
      case K::Identifier:
      case K::Constant: {
        for (std::size_t i = 0; i < params_.size(); ++i)
          if (params_[i] == e.text) { out.op(C::Argument, static_cast<std::int32_t>(i)); return out; }
        // POV-Ray's fncode.cpp (compile_variable): u and v are the x and y
        // registers, loaded from the parameter named x or u (y or v).
        if (e.text == "u" || e.text == "v" || e.text == "x" || e.text == "y")
          for (std::size_t i = 0; i < params_.size(); ++i)
            if (params_[i] == ((e.text == "u" || e.text == "x") ? (e.text == "u" ? "x" : "u")
                                                                : (e.text == "v" ? "y" : "v"))) {
              out.op(C::Argument, static_cast<std::int32_t>(i));
              return out;
            }
        const std::optional<Value> v = lookup_(e);
        if (!v) throw CompileError{"undeclared identifier '" + e.text + "' in a function", e.where};
        if (const double* f = std::get_if<double>(&*v)) { out.constant(*f); return out; }
        if (std::holds_alternative<FunctionValue>(*v))
          throw CompileError{"function '" + e.text + "' used without its arguments", e.where};
        throw CompileError{"'" + e.text + "' is " + type_name(*v) + "; a function computes with floats only", e.where};
      }
      case K::Unary: {
        out = expr(e.operands.at(0));
        if (e.text == "-") out.op(C::Negate);
        else if (e.text == "!") out.op(C::Not);
        return out;
      }
      case K::Binary: {
        out = expr(e.operands.at(0));
        for (std::size_t i = 0; i < e.operators.size(); ++i) {
          const auto it = operators().find(e.operators[i]);
          if (it == operators().end())
            throw CompileError{"operator '" + e.operators[i] + "' is not available in a function", e.operands[i + 1].where};
          out.append(expr(e.operands.at(i + 1)));
          out.op(it->second);
        }
        return out;
      }
      case K::Ternary:
        out = expr(e.operands.at(0));
        out.append(expr(e.operands.at(1)));
        out.append(expr(e.operands.at(2)));
        out.op(C::Choose);
        return out;
      case K::Call: return call(e);
      case K::MacroCall: return user_call(e);
      case K::Dot: return member(e);
      default:
        throw CompileError{"this expression is not available in a function that renders (floats only)", e.where};
    }
  }

 private:
  Code call(const ast::Expr& e) {
    const std::string& f = e.text;
    const auto& args = e.operands;
    auto need = [&](std::size_t n) {
      if (args.size() != n)
        throw CompileError{"'" + f + "' takes " + std::to_string(n) + " argument(s), " + std::to_string(args.size()) +
                               " given",
                           e.where};
    };
    Code out;
    if (auto it = unary_builtins().find(f); it != unary_builtins().end()) {
      need(1);
      out = expr(args[0]);
      out.op(it->second);
      return out;
    }
    if (auto it = binary_builtins().find(f); it != binary_builtins().end()) {
      need(2);
      out = expr(args[0]);
      out.append(expr(args[1]));
      out.op(it->second);
      return out;
    }
    if (f == "min" || f == "max") {
      if (args.empty()) throw CompileError{"'" + f + "' needs at least one argument", e.where};
      out = expr(args[0]);
      for (std::size_t i = 1; i < args.size(); ++i) {
        out.append(expr(args[i]));
        out.op(f == "min" ? C::Min : C::Max);
      }
      return out;
    }
    if (f == "select") {
      if (args.size() != 3 && args.size() != 4)
        throw CompileError{"'select' takes 3 or 4 arguments, " + std::to_string(args.size()) + " given", e.where};
      for (const auto& a : args) out.append(expr(a));
      out.op(C::Select, static_cast<std::int32_t>(args.size()));
      return out;
    }
    throw CompileError{"'" + f + "' is not available in a function that renders", e.where};
  }

  /// `F(x, y, z).red` of a pigment function F: a Read of that component
  /// at the point its three operands give (fncode.cpp's member access:
  /// x, y, z, t are red, green, blue, filter; gray weighs red, green and
  /// blue by 0.297, 0.589, 0.114).
  Code member(const ast::Expr& e) {
    const ast::Expr& of = e.operands.at(0);
    const FunctionValue* f = nullptr;
    std::optional<Value> v;
    if (of.kind == ast::Expr::Kind::Identifier) {
      // A declared vector or colour's component is a constant.
      const std::optional<Value> vec = lookup_(of);
      static const std::map<std::string, int> index = {{"x", 0}, {"u", 0}, {"red", 0}, {"y", 1}, {"v", 1}, {"green", 1},
                                                       {"z", 2}, {"blue", 2}, {"t", 3}, {"filter", 3}, {"transmit", 4}};
      const auto* vv = vec ? std::get_if<Vector>(&*vec) : nullptr;
      if (const auto it = index.find(e.text); vv && it != index.end() && it->second < vv->size) {
        Code out;
        out.constant(vv->c[static_cast<std::size_t>(it->second)]);
        return out;
      }
    }
    if (of.kind == ast::Expr::Kind::MacroCall) {
      ast::Expr name;
      name.kind = ast::Expr::Kind::Identifier;
      name.text = of.text;
      name.where = of.where;
      v = lookup_(name);
      if (v) f = std::get_if<FunctionValue>(&*v);
    }
    if (!f || !f->pigment)
      throw CompileError{"'." + e.text + "' in a function that renders reads a pigment function's colour only", e.where};
    using R = FunctionPigmentRead;
    static const std::map<std::string, R::Component> members = {
        {"x", R::Red},     {"u", R::Red},   {"red", R::Red},   {"y", R::Green},       {"v", R::Green},
        {"green", R::Green}, {"z", R::Blue}, {"blue", R::Blue}, {"t", R::Filter},      {"filter", R::Filter},
        {"transmit", R::Transmit}, {"gray", R::Gray}, {"grey", R::Gray}};
    const auto it = members.find(e.text);
    if (it == members.end())
      throw CompileError{"Invalid member access: valid member names are x, y, z, t, u, v, red, green, blue, grey, filter and transmit",
                         e.where};
    if (of.operands.size() != 3)
      throw CompileError{"pigment function '" + of.text + "' takes 3 argument(s), " + std::to_string(of.operands.size()) + " given",
                         of.where};
    Code out;
    for (const auto& a : of.operands) out.append(expr(a));
    out.read({f->pigment, it->second});
    return out;
  }

  /// A call of a declared function: its program, inlined, with each of its
  /// arguments replaced by the code of the caller's operand.
  Code user_call(const ast::Expr& e) {
    ast::Expr name;
    name.kind = ast::Expr::Kind::Identifier;
    name.text = e.text;
    name.where = e.where;
    const std::optional<Value> v = lookup_(name);
    if (!v) throw CompileError{"undeclared identifier '" + e.text + "'", e.where};
    const auto* f = std::get_if<FunctionValue>(&*v);
    if (!f) throw CompileError{"'" + e.text + "' is " + type_name(*v) + ", not a function", e.where};
    if (!f->program)
      throw CompileError{"function '" + e.text + "' cannot be evaluated while rendering: " + f->compile_message(), e.where};
    const Function& callee = *f->program;
    if (static_cast<int>(e.operands.size()) != callee.arity())
      throw CompileError{"function '" + e.text + "' takes " + std::to_string(callee.arity()) + " argument(s), " +
                             std::to_string(e.operands.size()) + " given",
                         e.where};
    std::vector<Code> operands;
    for (const auto& a : e.operands) operands.push_back(expr(a));
    Code out;
    for (const Op& op : callee.code) {
      if (op.code == C::Argument) out.append(operands.at(static_cast<std::size_t>(op.index)));
      else if (op.code == C::Constant) out.constant(callee.constants.at(static_cast<std::size_t>(op.index)));
      else if (op.code == C::Read) out.read(callee.pigment_reads.at(static_cast<std::size_t>(op.index)));
      else out.ops.push_back(op);
    }
    return out;
  }

  const std::vector<std::string>& params_;
  const FunctionLookup& lookup_;
};

}  // namespace

CompiledFunction compile_function(const std::vector<std::string>& params, const ast::Item& body,
                                  const FunctionLookup& lookup) {
  static const std::vector<std::string> xyz = {"x", "y", "z"};
  CompiledFunction out;
  try {
    const ast::ItemList& items = body.items;
    if (items.size() != 1 || items[0].kind != ast::Item::Kind::Value || items[0].args.size() != 1) {
      const std::string what = items.empty() ? "an empty function"
                               : items[0].kind == ast::Item::Kind::Block ? "a '" + items[0].keyword + "' function"
                                                                          : "this function";
      throw CompileError{what + " is not evaluated while rendering yet", body.where};
    }
    const ast::Expr& e = items[0].args[0];
    auto program = std::make_shared<Function>();
    program->where = body.where;
    if (e.kind == ast::Expr::Kind::Call && e.text == "internal") {
      // functions.inc: `function { internal(N) }`, called with N's own operands.
      if (e.operands.size() != 1 || e.operands[0].kind != ast::Expr::Kind::Number)
        throw CompileError{"'internal' takes the number of an internal function", e.where};
      const int number = static_cast<int>(e.operands[0].number);
      const int arity = internal_function_arity(number);
      if (arity == 0)
        throw CompileError{"internal function " + std::to_string(number) +
                               " is not one that functions.inc declares (0 to 76, 78)",
                           e.where};
      for (int i = 0; i < arity; ++i) {
        static const char* const xyz_names[] = {"x", "y", "z"};
        program->parameters.emplace_back(i < 3 ? std::string(xyz_names[i]) : "P" + std::to_string(i - 3));
        program->code.push_back({C::Argument, i});
      }
      program->code.push_back({C::Internal, number});
    } else {
      const std::vector<std::string>& names = params.empty() ? xyz : params;
      Compiler compiler(names, lookup);
      Code code = compiler.expr(e);
      program->parameters = names;
      program->code = std::move(code.ops);
      program->constants = std::move(code.constants);
      program->pigment_reads = std::move(code.reads);
    }
    if (program->stack_depth() > Function::kMaxStack)
      throw CompileError{"this function nests deeper than " + std::to_string(Function::kMaxStack) +
                             " pending values while rendering",
                         body.where};
    out.program = std::move(program);
  } catch (const CompileError& error) {
    out.error = error.message;
    out.error_where = error.where;
  }
  return out;
}

}  // namespace vermeer::lang
