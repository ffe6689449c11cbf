// Built-in functions (POV-Ray 3.7 documentation, "Float Functions",
// "Vector Functions", "String Functions").

#include "evaluator.hpp"

#include <vermeer/noise.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <unordered_map>

namespace vermeer::lang {

namespace {

/// The built-in functions by name, looked up once per call: the chain of
/// name comparisons it replaces cost a sixth of a macro-heavy scene's
/// evaluation (sin, cos and vrotate came after fifty of them).
enum Builtin : int {
  B_unknown,
  B_abs,
  B_acos,
  B_acosh,
  B_asc,
  B_asin,
  B_asinh,
  B_atan,
  B_atan2,
  B_atanh,
  B_bitwise_and,
  B_bitwise_or,
  B_bitwise_xor,
  B_ceil,
  B_chr,
  B_concat,
  B_cos,
  B_cosh,
  B_datetime,
  B_defined,
  B_degrees,
  B_dimension_size,
  B_dimensions,
  B_div,
  B_exp,
  B_file_exists,
  B_floor,
  B_inside,
  B_int,
  B_internal,
  B_ln,
  B_log,
  B_max,
  B_max_extent,
  B_min,
  B_min_extent,
  B_mod,
  B_pow,
  B_prod,
  B_radians,
  B_rand,
  B_seed,
  B_select,
  B_sin,
  B_sinh,
  B_sqr,
  B_sqrt,
  B_str,
  B_strcmp,
  B_strlen,
  B_strlwr,
  B_strupr,
  B_substr,
  B_sum,
  B_tan,
  B_tanh,
  B_trace,
  B_val,
  B_vaxis_rotate,
  B_vcross,
  B_vdot,
  B_vlength,
  B_vnormalize,
  B_vrotate,
  B_vstr,
  B_vturbulence,
};

Builtin builtin_id(const std::string& name) {
  static const std::unordered_map<std::string, Builtin> ids = {
      {"abs", B_abs},
      {"acos", B_acos},
      {"acosh", B_acosh},
      {"asc", B_asc},
      {"asin", B_asin},
      {"asinh", B_asinh},
      {"atan", B_atan},
      {"atan2", B_atan2},
      {"atanh", B_atanh},
      {"bitwise_and", B_bitwise_and},
      {"bitwise_or", B_bitwise_or},
      {"bitwise_xor", B_bitwise_xor},
      {"ceil", B_ceil},
      {"chr", B_chr},
      {"concat", B_concat},
      {"cos", B_cos},
      {"cosh", B_cosh},
      {"datetime", B_datetime},
      {"defined", B_defined},
      {"degrees", B_degrees},
      {"dimension_size", B_dimension_size},
      {"dimensions", B_dimensions},
      {"div", B_div},
      {"exp", B_exp},
      {"file_exists", B_file_exists},
      {"floor", B_floor},
      {"inside", B_inside},
      {"int", B_int},
      {"internal", B_internal},
      {"ln", B_ln},
      {"log", B_log},
      {"max", B_max},
      {"max_extent", B_max_extent},
      {"min", B_min},
      {"min_extent", B_min_extent},
      {"mod", B_mod},
      {"pow", B_pow},
      {"prod", B_prod},
      {"radians", B_radians},
      {"rand", B_rand},
      {"seed", B_seed},
      {"select", B_select},
      {"sin", B_sin},
      {"sinh", B_sinh},
      {"sqr", B_sqr},
      {"sqrt", B_sqrt},
      {"str", B_str},
      {"strcmp", B_strcmp},
      {"strlen", B_strlen},
      {"strlwr", B_strlwr},
      {"strupr", B_strupr},
      {"substr", B_substr},
      {"sum", B_sum},
      {"tan", B_tan},
      {"tanh", B_tanh},
      {"trace", B_trace},
      {"val", B_val},
      {"vaxis_rotate", B_vaxis_rotate},
      {"vcross", B_vcross},
      {"vdot", B_vdot},
      {"vlength", B_vlength},
      {"vnormalize", B_vnormalize},
      {"vrotate", B_vrotate},
      {"vstr", B_vstr},
      {"vturbulence", B_vturbulence},
  };
  const auto it = ids.find(name);
  return it == ids.end() ? B_unknown : it->second;
}

}  // namespace

Value Evaluator::call_builtin(const ast::Expr& e) {
  const std::string& f = e.text;
  const Builtin id = builtin_id(f);
  const auto& args = e.operands;
  auto need = [&](std::size_t n) {
    if (args.size() != n)
      reporter_.fail(e.where, "'" + f + "' takes " + std::to_string(n) + " argument(s), " +
                                  std::to_string(args.size()) + " given");
  };
  // The message is made only when it is needed.
  auto num = [&](std::size_t i) {
    Value v = eval(args.at(i));
    if (const double* d = std::get_if<double>(&v)) return *d;
    reporter_.fail(args[i].where, "expected a float for argument " + std::to_string(i + 1) + " of '" + f + "', found " +
                                      type_name(v));
  };
  auto vec = [&](std::size_t i) {
    Value v = eval(args.at(i));
    Vec3 out;
    if (!to_vec3(v, out)) reporter_.fail(args[i].where, "'" + f + "' needs a vector, found " + type_name(v));
    return out;
  };
  auto str = [&](std::size_t i) { return eval_string(args.at(i), ("'" + f + "'").c_str()); };
  auto vector3 = [](const Vec3& v) {
    Vector out;
    out.size = 3;
    out.c = {v.x, v.y, v.z, 0, 0};
    return Value{out};
  };
  auto domain = [&](bool ok) {
    if (!ok) reporter_.fail(e.where, "argument of '" + f + "' is out of its domain");
  };

  if (id == B_defined) {
    // defined(Identifier): true when declared; the argument is not evaluated.
    need(1);
    const ast::Expr& a = args[0];
    if (a.kind != ast::Expr::Kind::Identifier && a.kind != ast::Expr::Kind::MacroCall)
      return 1.0;  // any other expression is "defined"
    return lookup(a.text) ? 1.0 : 0.0;
  }
  if (id == B_select) {
    // select(A, neg, zero [, pos]): three arguments choose negative / non-negative.
    if (args.size() != 3 && args.size() != 4)
      reporter_.fail(e.where, "'select' takes 3 or 4 arguments, " + std::to_string(args.size()) + " given");
    const double a = num(0);
    if (args.size() == 3) return a < 0 ? eval(args[1]) : eval(args[2]);
    return a < 0 ? eval(args[1]) : a == 0 ? eval(args[2]) : eval(args[3]);
  }
  if (id == B_min || id == B_max) {
    if (args.empty()) reporter_.fail(e.where, "'" + f + "' needs at least one argument");
    double r = num(0);
    for (std::size_t i = 1; i < args.size(); ++i) r = id == B_min ? std::min(r, num(i)) : std::max(r, num(i));
    return r;
  }
  if (id == B_dimensions || id == B_dimension_size) {
    need(id == B_dimensions ? 1 : 2);
    const Value v = eval(args[0]);
    const auto* a = std::get_if<ArrayValue>(&v);
    if (!a) reporter_.fail(args[0].where, "'" + f + "' needs an array, found " + type_name(v));
    if (id == B_dimensions) return static_cast<double>(a->sizes.size());
    const double d = num(1);
    if (d < 1 || d > static_cast<double>(a->sizes.size()))
      return 0.0;  // POV-Ray: a dimension the array does not have has size 0
    return static_cast<double>(a->sizes[static_cast<std::size_t>(d) - 1]);
  }
  if (id == B_sum || id == B_prod) {
    // sum(i, from, to, expression): i runs over the whole numbers from..to.
    need(4);
    if (args[0].kind != ast::Expr::Kind::Identifier && args[0].kind != ast::Expr::Kind::Constant)
      reporter_.fail(args[0].where, "expected the name of the running variable in '" + f + "'");
    const double from = num(1), to = num(2);
    double r = id == B_sum ? 0.0 : 1.0;
    auto frame = function_frames_.empty() ? std::unordered_map<std::string, double>{} : function_frames_.back();
    uint64_t n = 0;
    for (double i = from; i <= to; i += 1.0) {
      if (++n > options_.limits.loop_iterations) reporter_.fail(e.where, "'" + f + "' ran more than the loop limit");
      frame[args[0].text] = i;
      function_frames_.push_back(frame);
      const double term = eval_float(args[3], ("the term of '" + f + "'").c_str());
      function_frames_.pop_back();
      r = id == B_sum ? r + term : r * term;
    }
    return r;
  }
  if (id == B_bitwise_and || id == B_bitwise_or || id == B_bitwise_xor) {
    if (args.size() < 2) reporter_.fail(e.where, "'" + f + "' needs at least two arguments");
    auto bits = [&](std::size_t i) { return static_cast<long long>(num(i)); };
    long long r = bits(0);
    for (std::size_t i = 1; i < args.size(); ++i)
      r = id == B_bitwise_and ? (r & bits(i)) : id == B_bitwise_or ? (r | bits(i)) : (r ^ bits(i));
    return static_cast<double>(r);
  }
  if (id == B_sqr) { need(1); const double a = num(0); return a * a; }
  if (id == B_internal) {
    need(1);
    reporter_.fail(e.where, "internal function " + std::to_string(static_cast<int>(num(0))) +
                                " (functions.inc) is evaluated only while rendering; it cannot be called here");
  }
  if (id == B_vturbulence) {
    // vturbulence(Lambda, Omega, Octaves, A): the turbulence warp's
    // displacement at A ("Vector Functions"); POV-Ray keeps the octaves in
    // 1..10 (express.cpp, "avoid domain errors"), and lambda and omega
    // in single precision (its TURB holds them as SNGL).
    need(4);
    const double lambda = static_cast<float>(num(0)), omega = static_cast<float>(num(1));
    const double count = num(2);
    const int octaves = !(count >= 1) ? 1 : count > 10 ? 10 : static_cast<int>(count);
    return vector3(pov_dturbulence(vec(3), octaves, omega, lambda));
  }
  if (id == B_trace || id == B_inside || id == B_min_extent || id == B_max_extent) return geometry_query(e);
  if (id == B_datetime) {
    if (args.empty() || args.size() > 2) reporter_.fail(e.where, "'datetime' takes 1 or 2 arguments");
    // datetime(days since 2000-01-01 [, strftime format]).
    const double days = num(0);
    const std::string format = args.size() > 1 ? str(1) : "%Y-%m-%d %H:%M:%SZ";
    const std::time_t t = static_cast<std::time_t>(946684800.0 + days * 86400.0);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[256];
    const std::size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
    return std::string(buf, n);
  }
  if (id == B_concat) {
    std::string r;
    for (std::size_t i = 0; i < args.size(); ++i) {
      r += str(i);
      if (r.size() > options_.limits.elements)
        reporter_.fail(e.where, "a string of more than " + std::to_string(options_.limits.elements) +
                                    " characters (raise the limit with --max-elements)");
    }
    return r;
  }

  using Fn1 = double (*)(double);
  static const std::pair<Builtin, Fn1> unary[] = {
      {B_abs, [](double a) { return std::abs(a); }},
      {B_sin, [](double a) { return std::sin(a); }},
      {B_cos, [](double a) { return std::cos(a); }},
      {B_tan, [](double a) { return std::tan(a); }},
      {B_atan, [](double a) { return std::atan(a); }},
      {B_sinh, [](double a) { return std::sinh(a); }},
      {B_cosh, [](double a) { return std::cosh(a); }},
      {B_tanh, [](double a) { return std::tanh(a); }},
      {B_asinh, [](double a) { return std::asinh(a); }},
      {B_exp, [](double a) { return std::exp(a); }},
      {B_floor, [](double a) { return std::floor(a); }},
      {B_ceil, [](double a) { return std::ceil(a); }},
      {B_int, [](double a) { return std::trunc(a); }},  // truncates toward zero
      {B_radians, [](double a) { return a * kPi / 180.0; }},
      {B_degrees, [](double a) { return a * 180.0 / kPi; }},
  };
  for (const auto& [name, fn] : unary)
    if (id == name) {
      need(1);
      return fn(num(0));
    }
  if (id == B_sqrt) { need(1); const double a = num(0); domain(a >= 0); return std::sqrt(a); }
  if (id == B_ln) { need(1); const double a = num(0); domain(a > 0); return std::log(a); }
  if (id == B_log) { need(1); const double a = num(0); domain(a > 0); return std::log10(a); }
  if (id == B_asin) { need(1); const double a = num(0); domain(std::abs(a) <= 1); return std::asin(a); }
  if (id == B_acos) { need(1); const double a = num(0); domain(std::abs(a) <= 1); return std::acos(a); }
  if (id == B_acosh) { need(1); const double a = num(0); domain(a >= 1); return std::acosh(a); }
  if (id == B_atanh) { need(1); const double a = num(0); domain(std::abs(a) < 1); return std::atanh(a); }
  if (id == B_atan2) { need(2); return std::atan2(num(0), num(1)); }
  if (id == B_pow) { need(2); return std::pow(num(0), num(1)); }
  if (id == B_mod) {
    // mod(a, b) = a - int(a/b)*b: the sign follows a (like fmod).
    need(2);
    const double b = num(1);
    if (b == 0.0) reporter_.fail(e.where, "division by zero in 'mod'");
    return std::fmod(num(0), b);
  }
  if (id == B_div) {
    need(2);
    const double b = num(1);
    if (b == 0.0) reporter_.fail(e.where, "division by zero in 'div'");
    return std::trunc(num(0) / b);
  }
  if (id == B_vlength) { need(1); return glm::length(vec(0)); }
  if (id == B_vnormalize) {
    need(1);
    const Vec3 v = vec(0);
    const double l = glm::length(v);
    if (l == 0.0) reporter_.fail(e.where, "cannot normalize a zero-length vector");
    return vector3(v / l);
  }
  if (id == B_vdot) { need(2); return glm::dot(vec(0), vec(1)); }
  if (id == B_vcross) { need(2); return vector3(glm::cross(vec(0), vec(1))); }
  if (id == B_vrotate) {
    need(2);
    const Vec3 p = vec(0), r = vec(1) * (kPi / 180.0);
    Vec3 q = p;
    q = {q.x, q.y * std::cos(r.x) - q.z * std::sin(r.x), q.y * std::sin(r.x) + q.z * std::cos(r.x)};
    q = {q.x * std::cos(r.y) + q.z * std::sin(r.y), q.y, -q.x * std::sin(r.y) + q.z * std::cos(r.y)};
    q = {q.x * std::cos(r.z) - q.y * std::sin(r.z), q.x * std::sin(r.z) + q.y * std::cos(r.z), q.z};
    return vector3(q);
  }
  if (id == B_vaxis_rotate) {
    need(3);
    const Vec3 p = vec(0), axis = glm::normalize(vec(1));
    const double a = num(2) * kPi / 180.0;
    // Rodrigues' formula, left-handed as rotate.
    const Vec3 r = p * std::cos(a) + glm::cross(axis, p) * std::sin(a) + axis * glm::dot(axis, p) * (1 - std::cos(a));
    return vector3(r);
  }
  if (id == B_strlen) { need(1); return static_cast<double>(str(0).size()); }
  if (id == B_strupr || id == B_strlwr) {
    need(1);
    std::string s = str(0);
    for (char& c : s) c = static_cast<char>(id == B_strupr ? std::toupper(static_cast<unsigned char>(c)) : std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  if (id == B_strcmp) { need(2); const int c = str(0).compare(str(1)); return static_cast<double>(c < 0 ? -1 : c > 0 ? 1 : 0); }
  if (id == B_substr) {
    need(3);
    const std::string s = str(0);
    const double start = num(1), length = num(2);
    if (start < 1 || length < 0 || start - 1 + length > static_cast<double>(s.size()))
      reporter_.fail(e.where, "'substr' range is outside the string");
    return s.substr(static_cast<std::size_t>(start - 1), static_cast<std::size_t>(length));
  }
  if (id == B_chr) { need(1); return std::string(1, static_cast<char>(static_cast<int>(num(0)))); }
  if (id == B_asc) { need(1); const std::string s = str(0); return s.empty() ? 0.0 : static_cast<double>(static_cast<unsigned char>(s[0])); }
  if (id == B_val) { need(1); return std::strtod(str(0).c_str(), nullptr); }
  if (id == B_str) {
    // str(value, length, precision): length 0 = no padding; negative
    // length pads with zeros; precision -1 = as many as needed.
    need(3);
    const double v = num(0);
    const int length = static_cast<int>(num(1)), precision = static_cast<int>(num(2));
    char buf[128];
    const int width = std::abs(length);
    if (precision < 0) std::snprintf(buf, sizeof buf, length < 0 ? "%0*g" : "%*g", width, v);
    else std::snprintf(buf, sizeof buf, length < 0 ? "%0*.*f" : "%*.*f", width, precision, v);
    return std::string(buf);
  }
  if (id == B_vstr) {
    // vstr(N, V, separator, length, precision): the first N components of V.
    need(5);
    Value v = eval(args[1]);
    Vector c;
    if (!to_components(v, c)) reporter_.fail(args[1].where, "'vstr' needs a vector");
    const int n = static_cast<int>(num(0));
    const std::string sep = str(2);
    const int length = static_cast<int>(num(3)), precision = static_cast<int>(num(4));
    std::string out;
    for (int i = 0; i < n && i < 5; ++i) {
      char buf[128];
      if (precision < 0) std::snprintf(buf, sizeof buf, "%*g", std::abs(length), c.c[static_cast<std::size_t>(i)]);
      else std::snprintf(buf, sizeof buf, "%*.*f", std::abs(length), precision, c.c[static_cast<std::size_t>(i)]);
      if (i) out += sep;
      out += buf;
    }
    return out;
  }
  if (id == B_file_exists) {
    need(1);
    std::error_code ec;
    return std::filesystem::exists(str(0), ec) ? 1.0 : 0.0;
  }
  if (id == B_seed) {
    need(1);
    if (rand_streams_ >= 64) reporter_.fail(e.where, "too many random streams");
    rand_state_[rand_streams_] = static_cast<uint64_t>(static_cast<int64_t>(num(0))) * 2654435761u + 1;
    return static_cast<double>(rand_streams_++);
  }
  if (id == B_rand) {
    need(1);
    const int s = static_cast<int>(num(0));
    if (s < 0 || s >= rand_streams_) reporter_.fail(e.where, "'rand' needs a stream made by 'seed'");
    // splitmix64: deterministic per seed.
    uint64_t z = (rand_state_[s] += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / 9007199254740992.0;
  }
  reporter_.fail(e.where, "function '" + f + "' is not supported yet");
}

}  // namespace vermeer::lang
