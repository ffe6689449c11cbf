// The motion path of motion.hpp. Rotations follow POV-Ray's `rotate`
// (documentation "Rotate"): about x, then y, then z, each by the
// left-hand rule, as lang's rotate_matrix.
#include "motion.hpp"

#include <algorithm>
#include <cmath>

namespace vermeer {
namespace {

Mat4 rotation(const Vec3& r) {
  Mat4 rx(1.0), ry(1.0), rz(1.0);  // glm is column-major: m[column][row]
  const double cx = std::cos(r.x), sx = std::sin(r.x);
  rx[1][1] = cx; rx[2][1] = -sx; rx[1][2] = sx; rx[2][2] = cx;
  const double cy = std::cos(r.y), sy = std::sin(r.y);
  ry[0][0] = cy; ry[2][0] = sy; ry[0][2] = -sy; ry[2][2] = cy;
  const double cz = std::cos(r.z), sz = std::sin(r.z);
  rz[0][0] = cz; rz[1][0] = -sz; rz[0][1] = sz; rz[1][1] = cz;
  return rz * ry * rx;
}

Mat4 step_matrix(const MotionPath::Step& s, double t, bool inverse) {
  using Kind = MotionPath::Step::Kind;
  Mat4 m(1.0);
  switch (s.kind) {
    case Kind::Fixed: return inverse ? s.inverse : s.matrix;
    case Kind::Translate: m[3] = Vec4((inverse ? -t : t) * s.amount, 1.0); return m;
    case Kind::Rotate: return inverse ? glm::transpose(rotation(t * s.amount)) : rotation(t * s.amount);
    case Kind::Scale:
      for (int i = 0; i < 3; ++i) {
        const double k = 1.0 + t * (s.amount[i] - 1.0);
        m[i][i] = inverse ? 1.0 / k : k;
      }
      return m;
  }
  return m;
}

double frobenius3(const Mat4& m) {
  double sum = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) sum += m[c][r] * m[c][r];
  return std::sqrt(sum);
}

}  // namespace

std::shared_ptr<const MotionPath> MotionPath::compose(const description::Motion& motion, const Mat4& parent,
                                                      const std::shared_ptr<const MotionPath>& outer) {
  auto path = std::make_shared<MotionPath>();
  const Mat4 f = parent * motion.after;
  Step to_local;
  to_local.matrix = glm::inverse(f);
  to_local.inverse = f;
  path->steps.push_back(to_local);
  for (const auto& s : motion.steps) {
    Step step;
    switch (s.kind) {
      case description::MotionStep::Kind::Translate: step.kind = Step::Kind::Translate; step.amount = s.amount; break;
      case description::MotionStep::Kind::Rotate: step.kind = Step::Kind::Rotate; step.amount = s.amount * (kPi / 180.0); break;
      case description::MotionStep::Kind::Scale: step.kind = Step::Kind::Scale; step.amount = s.amount; break;
    }
    path->steps.push_back(step);
  }
  Step back;
  back.matrix = f;
  back.inverse = glm::inverse(f);
  path->steps.push_back(back);
  if (outer) path->steps.insert(path->steps.end(), outer->steps.begin(), outer->steps.end());
  return path;
}

Mat4 MotionPath::at(double t) const {
  Mat4 m(1.0);
  for (const Step& s : steps) m = step_matrix(s, t, false) * m;
  return m;
}

Mat4 MotionPath::inverse_at(double t) const {
  Mat4 m(1.0);
  for (const Step& s : steps) m = m * step_matrix(s, t, true);
  return m;
}

bool MotionPath::moves() const {
  return std::any_of(steps.begin(), steps.end(), [](const Step& s) { return s.kind != Step::Kind::Fixed; });
}

int MotionPath::time_steps() const {
  double degrees = 0;
  for (const Step& s : steps)
    if (s.kind == Step::Kind::Rotate)
      degrees += (std::abs(s.amount.x) + std::abs(s.amount.y) + std::abs(s.amount.z)) * (180.0 / kPi);
  return std::min(2 + static_cast<int>(degrees / 15.0), 129);
}

Bounds3 MotionPath::swept_bounds(const Bounds3& rest, double t0, double t1) const {
  if (rest.empty()) return rest;
  Vec3 corners[8];
  for (int i = 0; i < 8; ++i)
    corners[i] = Vec3{(i & 1) ? rest.upper.x : rest.lower.x, (i & 2) ? rest.upper.y : rest.lower.y,
                      (i & 4) ? rest.upper.z : rest.lower.z};
  // A bound on |d/dt P(t) c| over the corners c and t in [0, 1]: through
  // each step, radius r of the point and speed v of it, starting at rest.
  double r = 0, v = 0;
  for (const Vec3& c : corners) r = std::max(r, glm::length(c));
  for (const Step& s : steps) {
    switch (s.kind) {
      case Step::Kind::Fixed: {
        const double a = frobenius3(s.matrix);
        r = a * r + glm::length(Vec3(s.matrix[3]));
        v = a * v;
        break;
      }
      case Step::Kind::Translate:
        r += glm::length(s.amount);
        v += glm::length(s.amount);
        break;
      case Step::Kind::Rotate:
        // Each of the three rotations' derivative has norm its angle.
        v += (std::abs(s.amount.x) + std::abs(s.amount.y) + std::abs(s.amount.z)) * r;
        break;
      case Step::Kind::Scale: {
        const Vec3 k = glm::abs(s.amount);
        const double largest = std::max({1.0, k.x, k.y, k.z});
        const Vec3 d = glm::abs(s.amount - Vec3(1.0));
        v = largest * v + std::max({d.x, d.y, d.z}) * r;
        r *= largest;
        break;
      }
    }
  }
  constexpr int kSamples = 8;
  const double spacing = (t1 - t0) / kSamples;
  Bounds3 out;
  for (int i = 0; i <= kSamples; ++i) {
    const Mat4 m = at(t0 + spacing * i);
    for (const Vec3& c : corners) out.extend(Vec3(m * Vec4(c, 1.0)));
  }
  // Between samples a corner is at most half a spacing of travel from one;
  // a relative margin covers the rounding of the sampled positions.
  const double widen = v * spacing * 0.5;
  const double magnitude = std::max(glm::length(out.lower), glm::length(out.upper));
  out.lower -= Vec3(widen + magnitude * 0x1.0p-40);
  out.upper += Vec3(widen + magnitude * 0x1.0p-40);
  return out;
}

}  // namespace vermeer
