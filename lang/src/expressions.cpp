// Expression evaluation (POV-Ray 3.7 documentation, "Float Expressions",
// "Vector Expressions", "Color Expressions"): floats, vectors and colours
// mix with POV-Ray's promotions; operators work component by component.

#include "evaluator.hpp"

#include <cmath>
#include <ctime>

namespace vermeer::lang {
namespace {

/// POV-Ray compares floats for equality with a small tolerance.
constexpr double kEqualEpsilon = 1e-10;

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

}  // namespace

double Evaluator::eval_float(const ast::Expr& e, const char* what) {
  Value v = eval(e);
  if (const double* f = std::get_if<double>(&v)) return *f;
  reporter_.fail(e.where, std::string("expected a float for ") + what + ", found " + type_name(v));
}

Value Evaluator::eval(const ast::Expr& e) {
  using K = ast::Expr::Kind;
  switch (e.kind) {
    case K::Number: return e.number;
    case K::String: return e.text;
    case K::Identifier: {
      if (!function_frames_.empty())
        if (auto it = function_frames_.back().find(e.text); it != function_frames_.back().end()) return it->second;
      const Symbol* s = lookup(e.text);
      if (!s) reporter_.fail(e.where, "undeclared identifier '" + e.text + "'");
      if (const Value* v = std::get_if<Value>(s)) return *v;
      reporter_.fail(e.where, "macro '" + e.text + "' used without '()'");
    }
    case K::Constant: {
      // In a user function x, y, z (and u, v, t) are its parameters.
      if (!function_frames_.empty())
        if (auto it = function_frames_.back().find(e.text); it != function_frames_.back().end()) return it->second;
      return constant(e);
    }
    case K::Vector: {
      if (e.operands.size() < 2 || e.operands.size() > 5)
        reporter_.fail(e.where, "a vector has 2 to 5 components, not " + std::to_string(e.operands.size()));
      Vector v;
      v.size = static_cast<int>(e.operands.size());
      for (std::size_t i = 0; i < e.operands.size(); ++i) v.c[i] = eval_float(e.operands[i], "a vector component");
      return v;
    }
    case K::Unary: {
      Value v = eval(e.operands.at(0));
      if (e.text == "!") {
        double f;
        if (!to_float(v, f)) reporter_.fail(e.where, "'!' needs a float, found " + type_name(v));
        return f == 0.0 ? 1.0 : 0.0;
      }
      if (e.text == "+") return v;
      if (double* f = std::get_if<double>(&v)) return -*f;
      if (Vector* x = std::get_if<Vector>(&v)) {
        for (auto& c : x->c) c = -c;
        return v;
      }
      if (Color5* c = std::get_if<Color5>(&v)) {
        *c = {-c->red, -c->green, -c->blue, -c->filter, -c->transmit};
        return v;
      }
      reporter_.fail(e.where, "cannot negate " + type_name(v));
    }
    case K::Binary: {
      Value acc = eval(e.operands.at(0));
      for (std::size_t i = 0; i < e.operators.size(); ++i) {
        const std::string& op = e.operators[i];
        // & and | do not short-circuit in POV-Ray; evaluate both sides.
        Value rhs = eval(e.operands.at(i + 1));
        acc = binary(op, acc, rhs, e.operands[i + 1].where);
      }
      return acc;
    }
    case K::Ternary:
      return truth(e.operands.at(0)) ? eval(e.operands.at(1)) : eval(e.operands.at(2));
    case K::Call: return call_builtin(e);
    case K::MacroCall: {
      const Symbol* s = lookup(e.text);
      if (!s) reporter_.fail(e.where, "undeclared identifier '" + e.text + "'");
      if (const MacroRef* m = std::get_if<MacroRef>(s)) {
        const MacroRef keep = *m;  // the body may redefine or #undef it
        return macro_value(*keep, e);
      }
      const Value v = std::get<Value>(*s);
      return call_value(v, e);
    }
    case K::Array: return array_expression(e);
    case K::ArrayInit: reporter_.fail(e.where, "an array initialiser '{...}' needs 'array[size]' before it");
    case K::Index: return index_expression(e);
    case K::Dot: return dot(eval(e.operands.at(0)), e.text, e.where);
    case K::Color: return color_expression(e);
    case K::Block: {
      reporter_.fail(e.where, "a '" + e.block->keyword + "' block cannot be used here");
    }
  }
  reporter_.fail(e.where, "cannot evaluate this expression");
}

Value Evaluator::constant(const ast::Expr& e) {
  const std::string& w = e.text;
  auto vec = [](int n, double a, double b, double c = 0, double d = 0) {
    Vector v;
    v.size = n;
    v.c = {a, b, c, d, 0};
    return Value{v};
  };
  if (w == "x") return vec(3, 1, 0, 0);
  if (w == "y") return vec(3, 0, 1, 0);
  if (w == "z") return vec(3, 0, 0, 1);
  if (w == "t") return vec(4, 0, 0, 0, 1);
  if (w == "u") return vec(2, 1, 0);
  if (w == "v") return vec(2, 0, 1);
  if (w == "pi") return kPi;
  if (w == "true" || w == "yes" || w == "on") return 1.0;
  if (w == "false" || w == "no" || w == "off") return 0.0;
  const LoadOptions& o = options_;
  if (w == "clock") return o.clock;
  if (w == "initial_clock") return o.initial_clock;
  if (w == "final_clock") return o.final_clock;
  if (w == "clock_delta") {
    // The clock step between frames ("clock_delta").
    const int frames = o.final_frame - o.initial_frame;
    return o.clock_on && frames > 0 ? (o.final_clock - o.initial_clock) / frames : 0.0;
  }
  if (w == "clock_on") return o.clock_on ? 1.0 : 0.0;
  if (w == "initial_frame") return static_cast<double>(o.initial_frame);
  if (w == "final_frame") return static_cast<double>(o.final_frame);
  if (w == "frame_number") return static_cast<double>(o.frame_number);
  if (w == "image_width") return static_cast<double>(options_.image_width);
  if (w == "image_height") return static_cast<double>(options_.image_height);
  if (w == "version") return version_;
  if (w == "now") {
    // Days since 2000-01-01 00:00 UTC ("now", 3.7).
    return (static_cast<double>(std::time(nullptr)) - 946684800.0) / 86400.0;
  }
  reporter_.fail(e.where, "'" + w + "' is not supported yet");
}

namespace {

/// The operators of a Binary chain, decoded once per use from their text
/// (comparing the text against each operator's cost a tenth of a macro-heavy
/// scene's evaluation).
enum class Op { And, Or, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, Add, Subtract, Multiply, Divide };

Op op_code(const std::string& op) {
  const bool two = op.size() > 1;
  switch (op[0]) {
    case '&': return Op::And;
    case '|': return Op::Or;
    case '<': return two ? Op::LessEqual : Op::Less;
    case '>': return two ? Op::GreaterEqual : Op::Greater;
    case '=': return Op::Equal;
    case '!': return Op::NotEqual;
    case '+': return Op::Add;
    case '-': return Op::Subtract;
    case '*': return Op::Multiply;
    default: return Op::Divide;
  }
}

}  // namespace

Value Evaluator::binary(const std::string& op, const Value& a, const Value& b, const SourceLocation& where) {
  const Op code = op_code(op);
  const double* fa = std::get_if<double>(&a);
  const double* fb = std::get_if<double>(&b);
  if (fa && fb) {
    // The common case first: two floats.
    const double x = *fa, y = *fb;
    switch (code) {
      case Op::And: return (x != 0 && y != 0) ? 1.0 : 0.0;
      case Op::Or: return (x != 0 || y != 0) ? 1.0 : 0.0;
      case Op::Less: return x < y ? 1.0 : 0.0;
      case Op::LessEqual: return x <= y ? 1.0 : 0.0;
      case Op::Greater: return x > y ? 1.0 : 0.0;
      case Op::GreaterEqual: return x >= y ? 1.0 : 0.0;
      case Op::Equal: return std::abs(x - y) < kEqualEpsilon ? 1.0 : 0.0;
      case Op::NotEqual: return std::abs(x - y) >= kEqualEpsilon ? 1.0 : 0.0;
      case Op::Add: return x + y;
      case Op::Subtract: return x - y;
      case Op::Multiply: return x * y;
      case Op::Divide:
        if (y == 0.0) reporter_.fail(where, "division by zero");
        return x / y;
    }
  }
  if (code == Op::And || code == Op::Or)
    reporter_.fail(where, "'" + op + "' needs floats, found " + type_name(fa ? b : a));
  if (code <= Op::NotEqual) {
    const auto* sa = std::get_if<std::string>(&a);
    const auto* sb = std::get_if<std::string>(&b);
    if (sa && sb) {
      // Strings compare as strcmp does.
      const int c = sa->compare(*sb);
      const bool r = code == Op::Less ? c < 0 : code == Op::LessEqual ? c <= 0 : code == Op::Greater ? c > 0
                   : code == Op::GreaterEqual ? c >= 0 : code == Op::Equal ? c == 0 : c != 0;
      return r ? 1.0 : 0.0;
    }
    reporter_.fail(where, "'" + op + "' compares floats, found " + type_name(fa ? b : a));
  }
  auto apply = [&](double x, double y) {
    switch (code) {
      case Op::Add: return x + y;
      case Op::Subtract: return x - y;
      case Op::Multiply: return x * y;
      default:
        if (y == 0.0) reporter_.fail(where, "division by zero");
        return x / y;
    }
  };
  // A colour on either side makes a colour: floats fill all five channels,
  // vectors give rgb (and f, t when they have them).
  if (std::holds_alternative<Color5>(a) || std::holds_alternative<Color5>(b)) {
    Color5 x, y;
    if (!to_color(a, x) || !to_color(b, y))
      reporter_.fail(where, "cannot use '" + op + "' with " + type_name(a) + " and " + type_name(b));
    return Color5{apply(x.red, y.red), apply(x.green, y.green), apply(x.blue, y.blue),
                  apply(x.filter, y.filter), apply(x.transmit, y.transmit)};
  }
  Vector x, y;
  if (!to_components(a, x) || !to_components(b, y))
    reporter_.fail(where, "cannot use '" + op + "' with " + type_name(a) + " and " + type_name(b));
  // A float takes the other's size; a shorter vector is padded with zeros.
  const int size = std::max(x.size == 1 ? 0 : x.size, y.size == 1 ? 0 : y.size);
  auto pad = [size](Vector& v) {
    if (v.size == 1) return;
    for (int i = v.size; i < size; ++i) v.c[static_cast<std::size_t>(i)] = 0.0;
  };
  pad(x);
  pad(y);
  Vector r;
  r.size = size;
  for (int i = 0; i < size; ++i) r.c[static_cast<std::size_t>(i)] = apply(x.c[static_cast<std::size_t>(i)], y.c[static_cast<std::size_t>(i)]);
  return r;
}

Value Evaluator::dot(const Value& v, const std::string& member, const SourceLocation& where) {
  Vector c;
  if (std::holds_alternative<double>(v) || !to_components(v, c))
    reporter_.fail(where, "'." + member + "' needs a vector or colour, found " + type_name(v));
  if (member == "gray" || member == "grey") {
    // POV-Ray 3.7's grey value of a colour (express.cpp's GREY_SCALE,
    // colour.h): 0.297 red + 0.589 green + 0.114 blue.
    return 0.297 * c.c[0] + 0.589 * c.c[1] + 0.114 * (c.size > 2 ? c.c[2] : 0.0);
  }
  int index = -1;
  if (member == "x" || member == "u" || member == "red") index = 0;
  else if (member == "y" || member == "v" || member == "green") index = 1;
  else if (member == "z" || member == "blue") index = 2;
  else if (member == "t" || member == "filter") index = 3;
  else if (member == "transmit") index = 4;
  if (index < 0) reporter_.fail(where, "unknown member '." + member + "'");
  if (index >= c.size) reporter_.fail(where, "'." + member + "' is beyond the " + std::to_string(c.size) + " components of " + type_name(v));
  return c.c[static_cast<std::size_t>(index)];
}

Value Evaluator::color_expression(const ast::Expr& e) {
  Color5 color{};
  if (!e.operands.empty()) {
    const Value base = eval(e.operands.front());
    const std::string& p = e.text;
    if (p.empty()) {
      if (!to_color(base, color)) reporter_.fail(e.operands.front().where, "expected a colour, found " + type_name(base));
    } else {
      // rgb takes 3 values, rgbf and rgbt 4, rgbft 5; a float fills them all.
      Vector v;
      if (!to_components(base, v)) reporter_.fail(e.operands.front().where, "expected a vector after '" + p + "', found " + type_name(base));
      const bool linear = p.rfind("srgb", 0) != 0;
      const std::string kind = linear ? p.substr(3) : p.substr(4);
      const int want = kind.empty() ? 3 : kind == "ft" ? 5 : 4;
      if (v.size == 1) v.size = want;
      if (v.size < want)
        reporter_.fail(e.operands.front().where, "'" + p + "' needs " + std::to_string(want) + " components, found " + type_name(base));
      color.red = v.c[0];
      color.green = v.c[1];
      color.blue = v.c[2];
      if (kind == "f") color.filter = v.c[3];
      else if (kind == "t") color.transmit = v.c[3];
      else if (kind == "ft") { color.filter = v.c[3]; color.transmit = v.c[4]; }
      if (!linear) {
        // srgb: the values are sRGB-encoded; store them linear.
        color.red = srgb_to_linear(color.red);
        color.green = srgb_to_linear(color.green);
        color.blue = srgb_to_linear(color.blue);
      }
    }
  }
  for (std::size_t i = 0; i < e.modifier_names.size(); ++i) {
    const double f = eval_float(e.modifier_values[i], e.modifier_names[i].c_str());
    const std::string& m = e.modifier_names[i];
    if (m == "red") color.red = f;
    else if (m == "green") color.green = f;
    else if (m == "blue") color.blue = f;
    else if (m == "filter") color.filter = f;
    else if (m == "transmit") color.transmit = f;
  }
  return color;
}

}  // namespace vermeer::lang
