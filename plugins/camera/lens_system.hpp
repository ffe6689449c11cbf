#pragma once
// A lens system from its prescription, traced exactly (Kolb, Mitchell and
// Hanrahan, "A realistic camera model for computer graphics", SIGGRAPH
// 1995): spherical refracting surfaces and an aperture stop on one axis,
// each with a clear aperture that stops the rays outside it. Header-only,
// for the `realistic` camera plugin and its tests.
//
// Prescription (the form of lens design tables, and of Kolb et al.'s and
// pbrt's lens files): one surface per line, front (the scene's side)
// first, four numbers - radius of curvature, thickness, index of
// refraction, aperture diameter - in millimetres; '#' starts a comment.
// The radius is positive when the centre of curvature lies behind the
// surface (towards the film), 0 for the aperture stop (a plane); the
// thickness is the distance to the next surface (for the last one, to the
// film; the focus replaces it); the index is that of the medium behind the
// surface, 0 or 1 for air.
//
// Coordinates: x, y across the axis, s along it from the front vertex
// (s = 0) towards the film.

#include <vermeer/math.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vermeer::lens {

struct Surface {
  double radius = 0;     ///< 0: the aperture stop
  double thickness = 0;  ///< to the next surface
  double ior = 1;        ///< of the medium behind it
  double aperture = 0;   ///< clear diameter
  double vertex = 0;     ///< s of its vertex
};

class LensSystem {
 public:
  /// Reads a prescription; throws std::runtime_error with the line at fault.
  static LensSystem read(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open the lens file " + path);
    LensSystem lens;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      std::istringstream fields(line);
      Surface s;
      if (!(fields >> s.radius)) continue;  // blank or comment
      std::string rest;
      if (!(fields >> s.thickness >> s.ior >> s.aperture) || (fields >> rest))
        throw std::runtime_error(path + ":" + std::to_string(number) +
                                 ": a surface is four numbers: radius, thickness, index, aperture (mm)");
      if (s.ior == 0) s.ior = 1;
      if (!(s.aperture > 0) || !(s.thickness >= 0) || !(s.ior >= 1) || !std::isfinite(s.radius))
        throw std::runtime_error(path + ":" + std::to_string(number) +
                                 ": needs an aperture above 0, a thickness of 0 or more and an index of 1 or more");
      if (s.radius != 0 && std::abs(s.radius) < s.aperture / 2)
        throw std::runtime_error(path + ":" + std::to_string(number) +
                                 ": a surface's radius must be at least half its aperture");
      lens.surfaces.push_back(s);
    }
    if (lens.surfaces.empty()) throw std::runtime_error("the lens file " + path + " has no surface");
    lens.place();
    return lens;
  }

  /// Sets the vertices from the thicknesses.
  void place() {
    double s = 0;
    for (Surface& surface : surfaces) {
      surface.vertex = s;
      s += surface.thickness;
    }
  }

  double rear_vertex() const { return surfaces.back().vertex; }
  double rear_aperture() const { return surfaces.back().aperture; }
  double front_aperture() const { return surfaces.front().aperture; }

  /// Traces a ray (x, y, s) through every surface, from the film to the
  /// scene (`to_scene`) or from the scene to the film; false when an
  /// aperture stops it or it is totally reflected.
  bool trace(Vec3& origin, Vec3& direction, bool to_scene) const {
    direction = glm::normalize(direction);
    const int n = static_cast<int>(surfaces.size());
    for (int k = 0; k < n; ++k) {
      const int i = to_scene ? n - 1 - k : k;
      const Surface& e = surfaces[static_cast<size_t>(i)];
      double t;
      Vec3 normal{0};
      if (e.radius == 0) {
        if (direction.z == 0) return false;
        t = (e.vertex - origin.z) / direction.z;
      } else {
        const Vec3 centre{0, 0, e.vertex + e.radius};
        const Vec3 oc = origin - centre;
        const double b = glm::dot(oc, direction);
        const double c = glm::dot(oc, oc) - e.radius * e.radius;
        const double disc = b * b - c;
        if (disc < 0) return false;
        const double root = std::sqrt(disc);
        // The cap about the vertex: the nearer crossing when the ray runs
        // towards the side the centre is on.
        const bool nearer = (direction.z > 0) == (e.radius > 0);
        t = nearer ? -b - root : -b + root;
        normal = (origin + t * direction - centre) / e.radius;
      }
      if (!(t > 0)) return false;
      origin += t * direction;
      if (origin.x * origin.x + origin.y * origin.y > 0.25 * e.aperture * e.aperture) return false;  // vignetted
      if (e.radius == 0) continue;
      // The media either side: behind surface i its own index, in front the previous one's.
      const double behind = e.ior, in_front = i > 0 ? surfaces[static_cast<size_t>(i - 1)].ior : 1.0;
      const double eta = to_scene ? behind / in_front : in_front / behind;
      if (glm::dot(normal, direction) > 0) normal = -normal;
      const double cos_i = -glm::dot(normal, direction);
      const double sin2_t = eta * eta * (1 - cos_i * cos_i);
      if (sin2_t > 1) return false;  // totally reflected: lost inside the lens
      direction = glm::normalize(eta * direction + (eta * cos_i - std::sqrt(1 - sin2_t)) * normal);
    }
    return true;
  }

  /// The film's s for which a point on the axis `distance` mm in front of
  /// the front vertex is in focus: where a paraxial ray from it, through
  /// the lens, crosses the axis. NaN when the lens does not bring it to a
  /// focus behind the rear surface.
  double focus(double distance) const {
    const double h = 1e-3 * front_aperture() / 2;
    Vec3 o{0, 0, -distance};
    Vec3 d{h, 0, distance};
    if (!trace(o, d, false) || !(d.x < 0)) return std::nan("");
    const double s = o.z - o.x * d.z / d.x;
    return s > rear_vertex() ? s : std::nan("");
  }

  std::vector<Surface> surfaces;
};

}  // namespace vermeer::lens
