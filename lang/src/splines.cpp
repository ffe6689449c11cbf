#include "splines.hpp"

#include <algorithm>

namespace vermeer::lang {
namespace {

bool is_spline_type(const std::string& k) {
  return k == "linear_spline" || k == "quadratic_spline" || k == "cubic_spline" || k == "natural_spline" ||
         k == "b_spline" || k == "bezier_spline";
}

using Points = std::vector<std::pair<double, Vector>>;

double linear(const Points& p, std::size_t i, std::size_t k, double t) {
  const double t1 = p[i].first, t2 = p[i + 1].first;
  const double v1 = p[i].second.c[k], v2 = p[i + 1].second.c[k];
  return (t - t1) * (v2 - v1) / (t2 - t1) + v1;
}

/// The parabola through points i-1, i, i+1.
double quadratic(const Points& p, std::size_t i, std::size_t k, double t) {
  const double p1 = p[i - 1].first, p2 = p[i].first, p3 = p[i + 1].first;
  const double v1 = p[i - 1].second.c[k], v2 = p[i].second.c[k], v3 = p[i + 1].second.c[k];
  // Lagrange form of the same parabola.
  return v1 * (t - p2) * (t - p3) / ((p1 - p2) * (p1 - p3)) + v2 * (t - p1) * (t - p3) / ((p2 - p1) * (p2 - p3)) +
         v3 * (t - p1) * (t - p2) / ((p3 - p1) * (p3 - p2));
}

/// Catmull-Rom between points i and i+1, tangents from the neighbours
/// scaled to the interval (POV-Ray's cubic_spline).
double catmull_rom(const Points& p, std::size_t i, std::size_t k, double t) {
  const double dt = p[i + 1].first - p[i].first;
  const double u = (t - p[i].first) / dt;
  auto slope = [&](std::size_t a) { return (p[a + 1].second.c[k] - p[a].second.c[k]) / (p[a + 1].first - p[a].first); };
  const double d0 = (slope(i - 1) + slope(i)) / 2 * dt;
  const double d1 = (slope(i + 1) + slope(i)) / 2 * dt;
  const double u2 = u * u, u3 = u2 * u;
  return p[i].second.c[k] * (2 * u3 - 3 * u2 + 1) + p[i + 1].second.c[k] * (3 * u2 - 2 * u3) +
         d0 * (u3 - 2 * u2 + u) + d1 * (u3 - u2);
}

/// Second derivatives of the natural cubic spline through the points in
/// component k (zero at both ends), by the tridiagonal sweep.
std::vector<double> natural_coefficients(const Points& p, std::size_t k) {
  const std::size_t n = p.size();
  std::vector<double> h(n), b(n), u(n), v(n), m(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = p[i + 1].first - p[i].first;
    b[i] = (p[i + 1].second.c[k] - p[i].second.c[k]) / h[i];
  }
  if (n < 3) return m;
  u[1] = 2 * (h[0] + h[1]);
  v[1] = 6 * (b[1] - b[0]);
  for (std::size_t i = 2; i + 1 < n; ++i) {
    u[i] = 2 * (h[i] + h[i - 1]) - h[i - 1] * h[i - 1] / u[i - 1];
    v[i] = 6 * (b[i] - b[i - 1]) - h[i - 1] * v[i - 1] / u[i - 1];
  }
  for (std::size_t i = n - 2; i > 0; --i) m[i] = (v[i] - h[i] * m[i + 1]) / u[i];
  return m;
}

double natural(const Points& p, const std::vector<double>& m, std::size_t i, std::size_t k, double t) {
  const double h = p[i + 1].first - p[i].first, d = t - p[i].first;
  const double c = m[i] / 2 + d * (m[i + 1] - m[i]) / (6 * h);
  const double slope = -(h / 6) * (m[i + 1] + 2 * m[i]) + (p[i + 1].second.c[k] - p[i].second.c[k]) / h + d * c;
  return p[i].second.c[k] + d * slope;
}

}  // namespace

SplineValue make_spline(const EItem& block, Reporter& reporter) {
  SplineValue out;
  out.where = block.where;
  std::vector<std::pair<const Value*, SourceLocation>> values;
  for (const auto& item : block.children) {
    if (item.kind == EItem::Kind::Value) {
      if (const auto* s = std::get_if<SplineValue>(&item.args[0]); s && values.empty()) {
        const SourceLocation where = out.where;
        out = *s;
        out.where = where;
        continue;
      }
      values.emplace_back(&item.args[0], item.where);
      continue;
    }
    if (item.kind == EItem::Kind::Keyword && is_spline_type(item.keyword)) {
      out.type = item.keyword;
      for (std::size_t i = 0; i < item.args.size(); ++i) values.emplace_back(&item.args[i], item.arg_where[i]);
      continue;
    }
    reporter.fail(item.where, "'" + item.keyword + "' is not allowed in 'spline'");
  }
  if (values.size() % 2 != 0)
    reporter.fail(values.back().second, "a spline takes pairs 'parameter, point'; the last point is missing");
  for (std::size_t i = 0; i < values.size(); i += 2) {
    double t;
    if (!to_float(*values[i].first, t))
      reporter.fail(values[i].second, "expected a float parameter in 'spline', found " + type_name(*values[i].first));
    Vector point;
    if (!to_components(*values[i + 1].first, point) || std::holds_alternative<Color5>(*values[i + 1].first))
      reporter.fail(values[i + 1].second, "expected a point in 'spline', found " + type_name(*values[i + 1].first));
    // A parameter given twice: the later point replaces the earlier one.
    auto it = std::find_if(out.points.begin(), out.points.end(), [&](const auto& p) { return p.first == t; });
    if (it != out.points.end()) it->second = point;
    else out.points.emplace_back(t, point);
  }
  std::stable_sort(out.points.begin(), out.points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (out.type == "b_spline" || out.type == "bezier_spline")
    reporter.unsupported("'" + out.type + "' (evaluated as linear_spline)", block.where);
  return out;
}

Vector spline_at(const SplineValue& s, double t) {
  const Points& p = s.points;
  Vector out;
  out.size = 1;
  for (const auto& e : p) out.size = std::max(out.size, e.second.size);
  if (p.empty()) return out;
  const std::size_t last = p.size() - 1;
  // i: the point at the end of t's segment; 0 before the first, n after
  // the last (POV-Ray's findt).
  std::size_t i;
  if (t <= p[0].first) i = 0;
  else if (t >= p[last].first) i = p.size();
  else i = static_cast<std::size_t>(std::upper_bound(p.begin(), p.end(), t, [](double a, const auto& e) { return a <= e.first; }) - p.begin());
  for (std::size_t k = 0; k < 5; ++k) {
    double& v = out.c[k];
    auto component = [&](std::size_t j) { return p[j].second.size == 1 ? p[j].second.c[0] : p[j].second.c[k]; };
    if (last == 0) { v = component(0); continue; }
    if (s.type == "cubic_spline") {
      if (last == 1) v = (component(0) + component(1)) / 2;
      else if (i < 2) v = component(1);
      else if (i >= last) v = component(last - 1);
      else v = catmull_rom(p, i - 1, k, t);
      continue;
    }
    if (i == 0) { v = component(0); continue; }
    if (i > last) { v = component(last); continue; }
    if (s.type == "quadratic_spline") {
      if (last == 1) v = linear(p, i - 1, k, t);
      else v = quadratic(p, i > 1 ? i - 1 : i, k, t);
    } else if (s.type == "natural_spline") {
      v = natural(p, natural_coefficients(p, k), i - 1, k, t);
    } else {
      v = linear(p, i - 1, k, t);
    }
  }
  return out;
}

}  // namespace vermeer::lang
