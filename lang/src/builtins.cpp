// Built-in functions (POV-Ray 3.7 documentation, "Float Functions",
// "Vector Functions", "String Functions").

#include "evaluator.hpp"

#include <vermeer/noise.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

namespace vermeer::lang {

Value Evaluator::call_builtin(const ast::Expr& e) {
  const std::string& f = e.text;
  const auto& args = e.operands;
  auto need = [&](std::size_t n) {
    if (args.size() != n)
      reporter_.fail(e.where, "'" + f + "' takes " + std::to_string(n) + " argument(s), " +
                                  std::to_string(args.size()) + " given");
  };
  auto num = [&](std::size_t i) { return eval_float(args.at(i), ("argument " + std::to_string(i + 1) + " of '" + f + "'").c_str()); };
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

  if (f == "defined") {
    // defined(Identifier): true when declared; the argument is not evaluated.
    need(1);
    const ast::Expr& a = args[0];
    if (a.kind != ast::Expr::Kind::Identifier && a.kind != ast::Expr::Kind::MacroCall)
      return 1.0;  // any other expression is "defined"
    return lookup(a.text) ? 1.0 : 0.0;
  }
  if (f == "select") {
    // select(A, neg, zero [, pos]): three arguments choose negative / non-negative.
    if (args.size() != 3 && args.size() != 4)
      reporter_.fail(e.where, "'select' takes 3 or 4 arguments, " + std::to_string(args.size()) + " given");
    const double a = num(0);
    if (args.size() == 3) return a < 0 ? eval(args[1]) : eval(args[2]);
    return a < 0 ? eval(args[1]) : a == 0 ? eval(args[2]) : eval(args[3]);
  }
  if (f == "min" || f == "max") {
    if (args.empty()) reporter_.fail(e.where, "'" + f + "' needs at least one argument");
    double r = num(0);
    for (std::size_t i = 1; i < args.size(); ++i) r = f == "min" ? std::min(r, num(i)) : std::max(r, num(i));
    return r;
  }
  if (f == "dimensions" || f == "dimension_size") {
    need(f == "dimensions" ? 1 : 2);
    const Value v = eval(args[0]);
    const auto* a = std::get_if<ArrayValue>(&v);
    if (!a) reporter_.fail(args[0].where, "'" + f + "' needs an array, found " + type_name(v));
    if (f == "dimensions") return static_cast<double>(a->sizes.size());
    const double d = num(1);
    if (d < 1 || d > static_cast<double>(a->sizes.size()))
      return 0.0;  // POV-Ray: a dimension the array does not have has size 0
    return static_cast<double>(a->sizes[static_cast<std::size_t>(d) - 1]);
  }
  if (f == "sum" || f == "prod") {
    // sum(i, from, to, expression): i runs over the whole numbers from..to.
    need(4);
    if (args[0].kind != ast::Expr::Kind::Identifier && args[0].kind != ast::Expr::Kind::Constant)
      reporter_.fail(args[0].where, "expected the name of the running variable in '" + f + "'");
    const double from = num(1), to = num(2);
    double r = f == "sum" ? 0.0 : 1.0;
    auto frame = function_frames_.empty() ? std::unordered_map<std::string, double>{} : function_frames_.back();
    uint64_t n = 0;
    for (double i = from; i <= to; i += 1.0) {
      if (++n > options_.limits.loop_iterations) reporter_.fail(e.where, "'" + f + "' ran more than the loop limit");
      frame[args[0].text] = i;
      function_frames_.push_back(frame);
      const double term = eval_float(args[3], ("the term of '" + f + "'").c_str());
      function_frames_.pop_back();
      r = f == "sum" ? r + term : r * term;
    }
    return r;
  }
  if (f == "bitwise_and" || f == "bitwise_or" || f == "bitwise_xor") {
    if (args.size() < 2) reporter_.fail(e.where, "'" + f + "' needs at least two arguments");
    auto bits = [&](std::size_t i) { return static_cast<long long>(num(i)); };
    long long r = bits(0);
    for (std::size_t i = 1; i < args.size(); ++i)
      r = f == "bitwise_and" ? (r & bits(i)) : f == "bitwise_or" ? (r | bits(i)) : (r ^ bits(i));
    return static_cast<double>(r);
  }
  if (f == "sqr") { need(1); const double a = num(0); return a * a; }
  if (f == "internal") {
    need(1);
    reporter_.fail(e.where, "internal function " + std::to_string(static_cast<int>(num(0))) +
                                " (functions.inc) is evaluated only while rendering; it cannot be called here");
  }
  if (f == "vturbulence") {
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
  if (f == "trace" || f == "inside" || f == "min_extent" || f == "max_extent") return geometry_query(e);
  if (f == "datetime") {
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
  if (f == "concat") {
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
  static const std::pair<const char*, Fn1> unary[] = {
      {"abs", [](double a) { return std::abs(a); }},
      {"sin", [](double a) { return std::sin(a); }},
      {"cos", [](double a) { return std::cos(a); }},
      {"tan", [](double a) { return std::tan(a); }},
      {"atan", [](double a) { return std::atan(a); }},
      {"sinh", [](double a) { return std::sinh(a); }},
      {"cosh", [](double a) { return std::cosh(a); }},
      {"tanh", [](double a) { return std::tanh(a); }},
      {"asinh", [](double a) { return std::asinh(a); }},
      {"exp", [](double a) { return std::exp(a); }},
      {"floor", [](double a) { return std::floor(a); }},
      {"ceil", [](double a) { return std::ceil(a); }},
      {"int", [](double a) { return std::trunc(a); }},  // truncates toward zero
      {"radians", [](double a) { return a * kPi / 180.0; }},
      {"degrees", [](double a) { return a * 180.0 / kPi; }},
  };
  for (const auto& [name, fn] : unary)
    if (f == name) {
      need(1);
      return fn(num(0));
    }
  if (f == "sqrt") { need(1); const double a = num(0); domain(a >= 0); return std::sqrt(a); }
  if (f == "ln") { need(1); const double a = num(0); domain(a > 0); return std::log(a); }
  if (f == "log") { need(1); const double a = num(0); domain(a > 0); return std::log10(a); }
  if (f == "asin") { need(1); const double a = num(0); domain(std::abs(a) <= 1); return std::asin(a); }
  if (f == "acos") { need(1); const double a = num(0); domain(std::abs(a) <= 1); return std::acos(a); }
  if (f == "acosh") { need(1); const double a = num(0); domain(a >= 1); return std::acosh(a); }
  if (f == "atanh") { need(1); const double a = num(0); domain(std::abs(a) < 1); return std::atanh(a); }
  if (f == "atan2") { need(2); return std::atan2(num(0), num(1)); }
  if (f == "pow") { need(2); return std::pow(num(0), num(1)); }
  if (f == "mod") {
    // mod(a, b) = a - int(a/b)*b: the sign follows a (like fmod).
    need(2);
    const double b = num(1);
    if (b == 0.0) reporter_.fail(e.where, "division by zero in 'mod'");
    return std::fmod(num(0), b);
  }
  if (f == "div") {
    need(2);
    const double b = num(1);
    if (b == 0.0) reporter_.fail(e.where, "division by zero in 'div'");
    return std::trunc(num(0) / b);
  }
  if (f == "vlength") { need(1); return glm::length(vec(0)); }
  if (f == "vnormalize") {
    need(1);
    const Vec3 v = vec(0);
    const double l = glm::length(v);
    if (l == 0.0) reporter_.fail(e.where, "cannot normalize a zero-length vector");
    return vector3(v / l);
  }
  if (f == "vdot") { need(2); return glm::dot(vec(0), vec(1)); }
  if (f == "vcross") { need(2); return vector3(glm::cross(vec(0), vec(1))); }
  if (f == "vrotate") {
    need(2);
    const Vec3 p = vec(0), r = vec(1) * (kPi / 180.0);
    Vec3 q = p;
    q = {q.x, q.y * std::cos(r.x) - q.z * std::sin(r.x), q.y * std::sin(r.x) + q.z * std::cos(r.x)};
    q = {q.x * std::cos(r.y) + q.z * std::sin(r.y), q.y, -q.x * std::sin(r.y) + q.z * std::cos(r.y)};
    q = {q.x * std::cos(r.z) - q.y * std::sin(r.z), q.x * std::sin(r.z) + q.y * std::cos(r.z), q.z};
    return vector3(q);
  }
  if (f == "vaxis_rotate") {
    need(3);
    const Vec3 p = vec(0), axis = glm::normalize(vec(1));
    const double a = num(2) * kPi / 180.0;
    // Rodrigues' formula, left-handed as rotate.
    const Vec3 r = p * std::cos(a) + glm::cross(axis, p) * std::sin(a) + axis * glm::dot(axis, p) * (1 - std::cos(a));
    return vector3(r);
  }
  if (f == "strlen") { need(1); return static_cast<double>(str(0).size()); }
  if (f == "strupr" || f == "strlwr") {
    need(1);
    std::string s = str(0);
    for (char& c : s) c = static_cast<char>(f == "strupr" ? std::toupper(static_cast<unsigned char>(c)) : std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  if (f == "strcmp") { need(2); const int c = str(0).compare(str(1)); return static_cast<double>(c < 0 ? -1 : c > 0 ? 1 : 0); }
  if (f == "substr") {
    need(3);
    const std::string s = str(0);
    const double start = num(1), length = num(2);
    if (start < 1 || length < 0 || start - 1 + length > static_cast<double>(s.size()))
      reporter_.fail(e.where, "'substr' range is outside the string");
    return s.substr(static_cast<std::size_t>(start - 1), static_cast<std::size_t>(length));
  }
  if (f == "chr") { need(1); return std::string(1, static_cast<char>(static_cast<int>(num(0)))); }
  if (f == "asc") { need(1); const std::string s = str(0); return s.empty() ? 0.0 : static_cast<double>(static_cast<unsigned char>(s[0])); }
  if (f == "val") { need(1); return std::strtod(str(0).c_str(), nullptr); }
  if (f == "str") {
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
  if (f == "vstr") {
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
  if (f == "file_exists") {
    need(1);
    std::error_code ec;
    return std::filesystem::exists(str(0), ec) ? 1.0 : 0.0;
  }
  if (f == "seed") {
    need(1);
    if (rand_streams_ >= 64) reporter_.fail(e.where, "too many random streams");
    rand_state_[rand_streams_] = static_cast<uint64_t>(static_cast<int64_t>(num(0))) * 2654435761u + 1;
    return static_cast<double>(rand_streams_++);
  }
  if (f == "rand") {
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
