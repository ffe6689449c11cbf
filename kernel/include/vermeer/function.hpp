#pragma once
// A user function as a plugin sees it (VM_PARAM_FUNCTION): POV-Ray 3.7's
// `function { ... }` ("User-Defined Functions"), compiled by the language
// into a small stack program, plain data, so the scene description stays
// free of syntax and the plugin needs nothing of the language to run it.
// Calls of other user functions are inlined by the compiler; identifiers
// are the values they had when the function was declared, as in POV-Ray.
//
// Evaluation is pure, reentrant and allocation-free (a fixed stack on the
// caller's stack), so a primitive may call it from many threads inside
// Embree's callbacks. Both arms of `c ? a : b` and select() are evaluated
// (they have no side effects) and one is kept.

#include <vermeer/functions_inc.hpp>
#include <vermeer/math.hpp>
#include <vermeer/noise.hpp>
#include <vermeer/source_location.hpp>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vermeer {

namespace description {
struct Pigment;
}

/// A value at a point that a function reads from outside its program and
/// only the kernel can compute (FunctionOpCode::Read). The kernel makes
/// one per read; a plugin calls it through Function as any other opcode.
class FunctionSource {
 public:
  virtual ~FunctionSource() = default;
  virtual double operator()(double x, double y, double z) const noexcept = 0;
};

/// `F(x, y, z).red` of a pigment function F (POV-Ray 3.7 "User-Defined
/// Functions", `function { pigment { ... } }`): which pigment, as the
/// scene describes it, and which component (fncode.cpp's member access).
/// PatternValue reads the pigment's pattern value itself, before any
/// colour map (`function { pattern { ... } }`, fnintern.cpp's f_pattern:
/// Evaluate_TPat, which can exceed 1: hexagon gives 2).
struct FunctionPigmentRead {
  enum Component { Red, Green, Blue, Filter, Transmit, Gray, PatternValue };  ///< .x .y .z .t are Red .. Filter
  std::shared_ptr<const description::Pigment> pigment;
  Component component = Red;
};

enum class FunctionOpCode : std::uint8_t {
  Constant,  ///< push constants[index]
  Argument,  ///< push args[index]
  // unary: replace the top
  Negate, Not, Abs, Sqr, Sqrt, Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Asinh, Acosh, Atanh, Exp, Ln,
  Log10, Floor, Ceil, Trunc, Radians, Degrees,
  // binary: pop b, replace a with a op b
  Add, Subtract, Multiply, Divide, Power, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual, And, Or, Atan2,
  Min, Max, Mod, IntDiv,
  // ternary: pop c, b; replace a with a != 0 ? b : c
  Choose,
  /// select(a, b, c[, d]): index = operand count (3 or 4); a < 0 ? b : a == 0 ? c : d (3: a < 0 ? b : c)
  Select,
  /// one of functions.inc's internal functions: index = its number; takes arity operands
  Internal,
  /// pop z, y; replace x with sources[index](x, y, z): a value only the kernel
  /// computes (a pigment's component, Function::pigment_reads[index])
  Read,
};

struct FunctionOp {
  FunctionOpCode code = FunctionOpCode::Constant;
  std::int32_t index = 0;
};

/// The internal functions of POV-Ray's functions.inc that a compiled
/// function may call (POV-Ray 3.7, "functions.inc"), by number, with the
/// count of operands each takes; 0 when not provided (functions_inc.hpp).
inline int internal_function_arity(int number);

class Function {
 public:
  static constexpr int kMaxStack = 64;

  std::vector<std::string> parameters;  ///< names, in call order (x, y, z by default)
  std::vector<FunctionOp> code;
  std::vector<double> constants;
  SourceLocation where;                 ///< the `function` keyword
  /// What each Read opcode reads, by its index (the language fills it in).
  std::vector<FunctionPigmentRead> pigment_reads;
  /// The kernel's evaluators of pigment_reads, in the same order, bound
  /// into a copy of the function before rendering; empty, every read gives 0.
  std::vector<std::shared_ptr<const FunctionSource>> sources;
  /// The scene's noise generator (global_settings noise_generator, 1 to 3),
  /// which f_noise3d uses; the kernel binds it before rendering.
  int noise_generator = 2;

  int arity() const { return static_cast<int>(parameters.size()); }

  /// f(args), where args holds arity() values.
  double operator()(const double* args) const noexcept;
  double operator()(double x, double y, double z) const noexcept {
    const double a[3] = {x, y, z};
    return (*this)(a);
  }
  /// The stack depth the program needs; the compiler keeps it within kMaxStack.
  int stack_depth() const noexcept;
};

using FunctionRef = std::shared_ptr<const Function>;

// ---------------------------------------------------------------- implementation

inline int internal_function_arity(int number) { return functions_inc::arity(number); }

inline int Function::stack_depth() const noexcept {
  int depth = 0, most = 0;
  for (const FunctionOp& op : code) {
    using C = FunctionOpCode;
    switch (op.code) {
      case C::Constant: case C::Argument: ++depth; break;
      case C::Choose: depth -= 2; break;
      case C::Select: depth -= op.index - 1; break;
      case C::Internal: depth -= internal_function_arity(op.index) - 1; break;
      case C::Read: depth -= 2; break;
      default:
        if (op.code >= C::Add && op.code <= C::IntDiv) --depth;
        break;
    }
    most = std::max(most, depth);
  }
  return most;
}

inline double Function::operator()(const double* args) const noexcept {
  using C = FunctionOpCode;
  double s[kMaxStack];
  int n = 0;  // entries in use; s[n - 1] is the top
  for (const FunctionOp& op : code) {
    switch (op.code) {
      case C::Constant: s[n++] = constants[static_cast<std::size_t>(op.index)]; break;
      case C::Argument: s[n++] = args[op.index]; break;
      case C::Negate: s[n - 1] = -s[n - 1]; break;
      case C::Not: s[n - 1] = s[n - 1] == 0 ? 1.0 : 0.0; break;
      case C::Abs: s[n - 1] = std::abs(s[n - 1]); break;
      case C::Sqr: s[n - 1] *= s[n - 1]; break;
      case C::Sqrt: s[n - 1] = std::sqrt(s[n - 1]); break;
      case C::Sin: s[n - 1] = std::sin(s[n - 1]); break;
      case C::Cos: s[n - 1] = std::cos(s[n - 1]); break;
      case C::Tan: s[n - 1] = std::tan(s[n - 1]); break;
      case C::Asin: s[n - 1] = std::asin(s[n - 1]); break;
      case C::Acos: s[n - 1] = std::acos(s[n - 1]); break;
      case C::Atan: s[n - 1] = std::atan(s[n - 1]); break;
      case C::Sinh: s[n - 1] = std::sinh(s[n - 1]); break;
      case C::Cosh: s[n - 1] = std::cosh(s[n - 1]); break;
      case C::Tanh: s[n - 1] = std::tanh(s[n - 1]); break;
      case C::Asinh: s[n - 1] = std::asinh(s[n - 1]); break;
      case C::Acosh: s[n - 1] = std::acosh(s[n - 1]); break;
      case C::Atanh: s[n - 1] = std::atanh(s[n - 1]); break;
      case C::Exp: s[n - 1] = std::exp(s[n - 1]); break;
      case C::Ln: s[n - 1] = std::log(s[n - 1]); break;
      case C::Log10: s[n - 1] = std::log10(s[n - 1]); break;
      case C::Floor: s[n - 1] = std::floor(s[n - 1]); break;
      case C::Ceil: s[n - 1] = std::ceil(s[n - 1]); break;
      case C::Trunc: s[n - 1] = std::trunc(s[n - 1]); break;
      case C::Radians: s[n - 1] *= kPi / 180.0; break;
      case C::Degrees: s[n - 1] *= 180.0 / kPi; break;
      case C::Add: --n; s[n - 1] += s[n]; break;
      case C::Subtract: --n; s[n - 1] -= s[n]; break;
      case C::Multiply: --n; s[n - 1] *= s[n]; break;
      case C::Divide: --n; s[n - 1] /= s[n]; break;
      case C::Power: --n; s[n - 1] = std::pow(s[n - 1], s[n]); break;
      case C::Less: --n; s[n - 1] = s[n - 1] < s[n] ? 1.0 : 0.0; break;
      case C::LessEqual: --n; s[n - 1] = s[n - 1] <= s[n] ? 1.0 : 0.0; break;
      case C::Greater: --n; s[n - 1] = s[n - 1] > s[n] ? 1.0 : 0.0; break;
      case C::GreaterEqual: --n; s[n - 1] = s[n - 1] >= s[n] ? 1.0 : 0.0; break;
      case C::Equal: --n; s[n - 1] = s[n - 1] == s[n] ? 1.0 : 0.0; break;
      case C::NotEqual: --n; s[n - 1] = s[n - 1] != s[n] ? 1.0 : 0.0; break;
      case C::And: --n; s[n - 1] = (s[n - 1] != 0 && s[n] != 0) ? 1.0 : 0.0; break;
      case C::Or: --n; s[n - 1] = (s[n - 1] != 0 || s[n] != 0) ? 1.0 : 0.0; break;
      case C::Atan2: --n; s[n - 1] = std::atan2(s[n - 1], s[n]); break;
      case C::Min: --n; s[n - 1] = std::min(s[n - 1], s[n]); break;
      case C::Max: --n; s[n - 1] = std::max(s[n - 1], s[n]); break;
      case C::Mod: --n; s[n - 1] = std::fmod(s[n - 1], s[n]); break;
      case C::IntDiv: --n; s[n - 1] = std::trunc(s[n - 1] / s[n]); break;
      case C::Choose: n -= 2; s[n - 1] = s[n - 1] != 0 ? s[n] : s[n + 1]; break;
      case C::Select: {
        // POV-Ray's select(A, B, C [, D]): B when A < 0, C when A == 0 (or A >= 0 with three), D when A > 0.
        n -= op.index - 1;
        const double a = s[n - 1];
        s[n - 1] = op.index == 3 ? (a < 0 ? s[n] : s[n + 1]) : (a < 0 ? s[n] : a == 0 ? s[n + 1] : s[n + 2]);
        break;
      }
      case C::Internal: {
        const int k = internal_function_arity(op.index);
        n -= k - 1;
        s[n - 1] = functions_inc::evaluate(op.index, &s[n - 1], noise_generator);
        break;
      }
      case C::Read: {
        n -= 2;
        const auto i = static_cast<std::size_t>(op.index);
        s[n - 1] = i < sources.size() && sources[i] ? (*sources[i])(s[n - 1], s[n], s[n + 1]) : 0.0;
        break;
      }
    }
  }
  return n > 0 ? s[n - 1] : 0.0;
}

}  // namespace vermeer
