// Whole renders checking POV-Ray 3.7's interior and finish model
// (trace.cpp, ComputeLightedTexture / ComputeRefraction /
// ComputeShadowTexture) against values worked out by hand.
#include "kernel_test_support.hpp"

#include <vermeer/kernel/renderer.hpp>
#include <vermeer/noise.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace vermeer {
namespace {

using test::camera;
using test::plugins;
using test::point_light;
using test::rgb;
using test::sphere;

constexpr int kSize = 33;  // odd: the centre pixel's ray goes straight at look_at
const Rgb kBackground{0.2, 0.4, 0.6};

Rgb centre(const description::Scene& s) {
  RenderOptions o;
  o.width = kSize;
  o.height = kSize;
  auto scene = build_scene(s, plugins(), o);
  RenderStatistics stats;
  return scene->render(o, stats).mean(kSize / 2, kSize / 2);
}

description::Object plane(Vec3 normal, double distance, Color5 color) {
  description::Object o;
  o.shape = test::call("plane", {test::param("normal", normal), test::param("distance", distance)});
  o.texture.edit().pigment.color = color;
  return o;
}

/// No light of its own: only what comes through or is reflected shows.
void dark(description::Finish& f) {
  f.ambient = Rgb(0);
  f.diffuse = 0;
}

description::Scene through_sphere(double ior, double fade_distance, double fade_power, Rgb fade_color) {
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Object glass = sphere({0, 0, 0}, 1, Color5{1, 1, 1, 0, 1});
  dark(glass.texture.edit().finish);
  glass.interior.ior = ior;
  glass.interior.fade_distance = fade_distance;
  glass.interior.fade_power = fade_power;
  glass.interior.fade_color = fade_color;
  s.objects.push_back(glass);
  return s;
}

void expect_rgb(const Rgb& got, const Rgb& want, double tolerance = 1e-9) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(got.z, want.z, tolerance);
}

TEST(Interior, ClearGlassHeadOnShowsTheBackgroundUnchanged) {
  // Normal incidence: refraction does not bend the ray, whatever the ior.
  expect_rgb(centre(through_sphere(1.5, 0, 0, Rgb(0))), kBackground);
}

TEST(Interior, FadePowerDimsByOneOverOnePlusDistanceRatioToThePower) {
  // The ray travels 2 inside: 1 / (1 + (2 / 1)^1) of the light is left,
  // fading towards black.
  expect_rgb(centre(through_sphere(1.5, 1.0, 1.0, Rgb(0))), kBackground / 3.0);
  // Towards a fade colour: fc + (1 - fc) / (1 + (2 / 4)^2).
  const Rgb fc{0.5, 1.0, 0.0};
  const Rgb k = fc + (Rgb(1.0) - fc) / 1.25;
  expect_rgb(centre(through_sphere(1.5, 4.0, 2.0, fc)), kBackground * k);
}

TEST(Interior, FadePowerOf1000OrMoreIsExponential) {
  const Rgb fc{0.25, 0.5, 1.0};
  const Rgb k = glm::exp(-(Rgb(1.0) - fc) * (2.0 / 1.5));
  expect_rgb(centre(through_sphere(1.5, 1.5, 1000, fc)), kBackground * k);
}

/// Camera below the plane y = 0 (inside its solid), looking up at
/// `angle` from the normal through a filtering "glass" of ior 1.5.
description::Scene under_glass(double angle_degrees) {
  description::Scene s;
  const double a = angle_degrees * kPi / 180;
  s.camera = camera({0, -1, 0}, {std::tan(a), 0, 0});
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Object glass = plane({0, 1, 0}, 0, Color5{0.5, 0.5, 0.5, 1, 0});
  dark(glass.texture.edit().finish);
  glass.interior.ior = 1.5;
  s.objects.push_back(glass);
  return s;
}

TEST(Interior, BelowTheCriticalAngleLightIsRefractedAndFiltered) {
  // asin(1/1.5) = 41.8 degrees. At 30 the ray leaves, filtered by the
  // pigment colour (filter 1: colour times filter).
  expect_rgb(centre(under_glass(30)), kBackground * 0.5);
}

TEST(Interior, PastTheCriticalAngleTotalInternalReflectionIsNotFiltered) {
  // At 60 degrees all light is reflected back down, to the background
  // below, and POV-Ray does not filter it by the pigment.
  expect_rgb(centre(under_glass(60)), kBackground);
}

/// Camera looking at a sphere head on; what it reflects is the background
/// behind the camera.
description::Scene mirror_sphere(const description::Finish& finish, Color5 color = rgb(1, 1, 1)) {
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Object o = sphere({0, 0, 0}, 1, color);
  o.texture.edit().finish = finish;
  o.interior.ior = 1.5;
  s.objects.push_back(o);
  return s;
}

TEST(Finish, FresnelReflectionHeadOnIsFourPercentForGlass) {
  description::Finish f;
  dark(f);
  f.reflection_max = Rgb(1.0);
  f.reflection_fresnel = true;
  expect_rgb(centre(mirror_sphere(f)), kBackground * 0.04);
}

TEST(Finish, ReflectionFacingIsTheMinimum) {
  description::Finish f;
  dark(f);
  f.reflection_min = Rgb(0.2);
  f.reflection_max = Rgb(0.9);
  f.reflection_falloff = 3;
  expect_rgb(centre(mirror_sphere(f)), kBackground * 0.2);
}

TEST(Finish, ReflectionExponentRaisesTheReflectedColour) {
  description::Finish f;
  dark(f);
  f.reflection_min = f.reflection_max = Rgb(0.5);
  f.reflection_exponent = 2;
  const Rgb want = 0.5 * Rgb(std::sqrt(kBackground.x), std::sqrt(kBackground.y), std::sqrt(kBackground.z));
  expect_rgb(centre(mirror_sphere(f)), want);
}

TEST(Finish, MetallicReflectionTakesTheSurfaceColourFacing) {
  description::Finish f;
  dark(f);
  f.reflection_min = f.reflection_max = Rgb(0.5);
  f.reflection_metallic = 1;
  const Rgb c{0.9, 0.6, 0.2};
  // Facing, POV-Ray's empirical curve is (almost exactly) 0: full tint.
  expect_rgb(centre(mirror_sphere(f, rgb(c.x, c.y, c.z))), 0.5 * c * kBackground, 1e-6);
}

TEST(Finish, ConserveEnergyTakesTheReflectedShareFromTheTransmitted) {
  // Looking down through a transmitting plane that also reflects 0.5: the
  // background comes through and is reflected. Without conserve_energy
  // the two add to 1.5 times it; with it, to exactly 1.
  description::Scene s;
  s.camera = camera({0, 3, 0}, {0, 0, 0.001});
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Object glass = plane({0, 1, 0}, 0, Color5{1, 1, 1, 0, 1});
  dark(glass.texture.edit().finish);
  glass.texture.edit().finish.reflection_min = glass.texture.edit().finish.reflection_max = Rgb(0.5);
  s.objects.push_back(glass);
  expect_rgb(centre(s), kBackground * 1.5);
  s.objects[0].texture.edit().finish.conserve_energy = true;
  expect_rgb(centre(s), kBackground);
}

description::Scene lit_plane(Vec3 light) {
  description::Scene s;
  s.camera = camera({0, 5, 0}, {0, 0, 0.001});
  s.lights.push_back(point_light(light, rgb(1, 1, 1)));
  s.objects.push_back(plane({0, 1, 0}, 0, rgb(0.8, 0.4, 0.2)));
  return s;
}

TEST(Finish, DiffuseBackLightsASurfaceFromBehind) {
  description::Scene s = lit_plane({0, -5, 0});
  // Without diffuse_back: ambient only.
  expect_rgb(centre(s), 0.1 * Rgb(0.8, 0.4, 0.2), 1e-9);
  s.objects[0].texture.edit().finish.diffuse_back = 0.5;
  // |N.L| = 1: ambient 0.1 plus backside diffuse 0.5.
  expect_rgb(centre(s), 0.6 * Rgb(0.8, 0.4, 0.2), 1e-6);
}

TEST(Finish, MetallicHighlightsTakeThePigmentColour) {
  description::Scene s = lit_plane({0, 5, 0});
  description::Finish& f = s.objects[0].texture.edit().finish;
  f.ambient = Rgb(0);
  f.diffuse = 0;
  f.phong = 1;
  // (Not quite head on: the camera looks a hair off the axis.)
  expect_rgb(centre(s), Rgb(1.0), 1e-5);  // head on: the light's colour
  f.metallic = 1;
  expect_rgb(centre(s), Rgb(0.8, 0.4, 0.2), 1e-5);  // facing: the pigment's
}

TEST(Finish, IridescenceModulatesEachChannelByFilmInterference) {
  description::Scene s = lit_plane({0, 5, 0});
  description::Finish& f = s.objects[0].texture.edit().finish;
  f.ambient = Rgb(0);
  f.irid = 0.4;
  f.irid_thickness = 0.3;
  // Head on with the light at the eye: phase 2 pi t (1 + 1), and each
  // channel is scaled by 1 + irid cos(phase / wavelength).
  const double phase = 2 * kPi * 0.3 * 2;
  const Rgb wl{0.70, 0.52, 0.48};
  const Rgb factor{1 + 0.4 * std::cos(phase / wl.x), 1 + 0.4 * std::cos(phase / wl.y), 1 + 0.4 * std::cos(phase / wl.z)};
  expect_rgb(centre(s), 0.6 * Rgb(0.8, 0.4, 0.2) * factor, 1e-6);
}

TEST(Finish, IridTurbulenceVariesTheFilmThicknessByTheScenesNoiseAtThePoint) {
  // A plane at y = 0.21 seen from straight above (0.37, 5, 0.53), the light
  // at the eye: the centre ray hits (0.37, 0.21, 0.53 + 4.79 * 0.001 / 5).
  description::Scene s;
  s.camera = camera({0.37, 5, 0.53}, {0.37, 0, 0.531});
  s.lights.push_back(point_light({0.37, 5, 0.53}, rgb(1, 1, 1)));
  s.objects.push_back(plane({0, 1, 0}, 0.21, rgb(0.8, 0.4, 0.2)));
  description::Finish& f = s.objects[0].texture.edit().finish;
  f.ambient = Rgb(0);
  f.irid = 0.4;
  f.irid_thickness = 0.3;
  f.irid_turbulence = 0.75;
  const Vec3 hit{0.37, 0.21, 0.53 + 4.79 * 0.001 / 5};
  // POV-Ray's ComputeIridColour: thickness * (1 + turbulence * (2 T - 1)),
  // T five octaves of the scene's noise (generator 2) at the point.
  const double noise = 2.0 * pov_turbulence(hit, 5, 0.5, 2.0, 2) - 1.0;
  ASSERT_GT(std::abs(noise), 0.05);  // the point is one where the noise is felt
  const double t = 0.3 * (1.0 + 0.75 * noise);
  auto factor = [](double thickness) {
    const double phase = 2 * kPi * thickness * 2;
    const Rgb wl{0.70, 0.52, 0.48};
    return Rgb{1 + 0.4 * std::cos(phase / wl.x), 1 + 0.4 * std::cos(phase / wl.y), 1 + 0.4 * std::cos(phase / wl.z)};
  };
  const Rgb got = centre(s);
  expect_rgb(got, 0.6 * Rgb(0.8, 0.4, 0.2) * factor(t), 1e-6);
  EXPECT_GT(glm::length(got - 0.6 * Rgb(0.8, 0.4, 0.2) * factor(0.3)), 0.01);
}

TEST(Rainbow, TheSkySeenInTheBandTakesTheMapsColourThroughItsFilterAndTransmit) {
  // The centre ray looks along the antisolar direction, the middle of a
  // band from -5 to 5 degrees: index 0.5. A ray that leaves the scene has
  // gone 2e10, so exp(-depth / distance) is 0 and the colour's transmit
  // (0.25) is what is left of the sky (POV-Ray's ComputeRainbow).
  description::Scene s;
  s.camera = camera({0, 0, 0}, {0, 0, 1});
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Rainbow r;
  r.direction = Vec3(0, 0, 1);
  r.angle = -5 * kPi / 180;
  r.width = 10 * kPi / 180;
  r.color_map = {{0.0, Color5{1, 0.5, 0, 0.4, 0.25}}, {1.0, Color5{0, 0.5, 1, 0.4, 0.25}}};
  s.rainbows.push_back(r);
  const Rgb cr{0.5, 0.5, 0.5};
  const double k = 0.25, f = 0.4 * (1 - k);
  expect_rgb(centre(s), k * kBackground * (Rgb(1 - f) + f * cr) + (1 - k) * cr, 1e-6);
  // An arc of 10 degrees either side of `up` leaves out the centre ray (at 90).
  s.rainbows[0].arc_angle = 10 * kPi / 180;
  expect_rgb(centre(s), kBackground, 1e-9);
}

TEST(Finish, CrandDimsByHalfItsAmountOnAverage) {
  description::Scene s = lit_plane({0, 5, 0});
  s.objects[0].texture.edit().finish.ambient = Rgb(0);
  s.objects[0].texture.edit().finish.crand = 0.2;
  RenderOptions o;
  o.width = 64;
  o.height = 64;
  auto scene = build_scene(s, plugins(), o);
  RenderStatistics stats;
  const Film film = scene->render(o, stats);
  RenderOptions plain = o;
  description::Scene s0 = lit_plane({0, 5, 0});
  s0.objects[0].texture.edit().finish.ambient = Rgb(0);
  auto scene0 = build_scene(s0, plugins(), plain);
  const Film film0 = scene0->render(plain, stats);
  double lost = 0, spread = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double d = (film0.mean(x, y).x - film.mean(x, y).x) / 0.8;  // in units of intensity
      lost += d;
      spread += d * d;
    }
  const double n = 64.0 * 64.0;
  const double mean = lost / n;
  const double variance = spread / n - mean * mean;
  // Uniform on [0, 0.2]: mean 0.1, variance 0.04 / 12.
  EXPECT_NEAR(mean, 0.1, 0.005);
  EXPECT_NEAR(variance, 0.04 / 12, 0.0005);
}

TEST(Shadows, LightFadesInsideTheObjectItCrosses) {
  // Camera and light straight above a clear unit sphere with fading glass
  // over a white floor. The camera's centre ray crosses 2 of glass to
  // reach the floor (1/(1 + 2/1) = 1/3 is left), and the floor point's
  // shadow ray crosses the same 2 back to the light: it enters at the
  // first surface and leaves at the second, fading by 1/3 again.
  description::Scene s;
  s.camera = camera({0, 10, 0}, {0, 0, 0.001});
  s.lights.push_back(point_light({0, 20, 0}, rgb(1, 1, 1)));
  description::Object floor = plane({0, 1, 0}, -2, rgb(1, 1, 1));
  floor.texture.edit().finish.ambient = Rgb(0);
  floor.texture.edit().finish.diffuse = 1;
  s.objects.push_back(floor);
  description::Object glass = sphere({0, 0, 0}, 1, Color5{1, 1, 1, 0, 1});
  dark(glass.texture.edit().finish);
  glass.interior.fade_distance = 1;
  glass.interior.fade_power = 1;
  s.objects.push_back(glass);
  expect_rgb(centre(s), Rgb(1.0 / 9.0), 1e-6);
}

TEST(Shadows, AMeshFaceFiltersWithItsOwnTexture) {
  // A white floor seen from below a mesh2 square, the light straight above:
  // the floor point's shadow ray crosses the square at (0.2, 0, -0.3), on
  // face 0. The faces wear texture_list entries of their own, which filter
  // the shadow (POV-Ray's ComputeShadowColour filters by the textures
  // Determine_Textures gives); the object's own texture is opaque.
  auto floor_with = [](std::vector<Parameter> face_textures) {
    description::Scene s;
    s.camera = camera({0.2, -1, -0.3}, {0.2, -2, -0.3 + 1e-4});
    s.lights.push_back(point_light({0.2, 20, -0.3}, rgb(1, 1, 1)));
    description::Object floor = plane({0, 1, 0}, -2, rgb(1, 1, 1));
    floor.texture.edit().finish.ambient = Rgb(0);
    floor.texture.edit().finish.diffuse = 1;
    s.objects.push_back(floor);
    description::Object mesh;
    std::vector<Parameter> ps{test::param("vertex_vectors", VectorList{{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}),
                              test::param("face_indices", VectorList{{0, 1, 2}, {0, 2, 3}})};
    for (auto& p : face_textures) ps.push_back(std::move(p));
    mesh.shape = test::call("mesh2", std::move(ps));
    mesh.texture.edit().pigment.color = rgb(0.3, 0.3, 0.3);
    description::Texture clear;
    clear.pigment.color = Color5{1, 0.5, 0.25, 1, 0};
    description::Texture opaque;
    opaque.pigment.color = rgb(0.9, 0.9, 0.9);
    mesh.texture_list = {clear, opaque};
    s.objects.push_back(mesh);
    return centre(s);
  };
  const Rgb filter{1, 0.5, 0.25};
  // Face 0 wears the clear texture, face 1 the opaque one.
  expect_rgb(floor_with({test::param("face_textures", VectorList{{0, 0, 0}, {1, 1, 1}})}), filter, 1e-6);
  // The other way round, and with no face textures: the shadow is black.
  expect_rgb(floor_with({test::param("face_textures", VectorList{{1, 1, 1}, {0, 0, 0}})}), Rgb(0), 1e-12);
  expect_rgb(floor_with({}), Rgb(0), 1e-12);
  // Corner textures, clear at corners 0 and 1 and opaque at corner 2: the
  // filter is the blend by the crossing's barycentric weights. At (x, z)
  // corner 2's weight is (1 + z) / 2 (0.35 at z = -0.3). The centre ray
  // meets the floor at z = -0.3 + 1e-4, where the camera looks, and the
  // shadow ray from there to the light crosses y = 0 at z = -0.3 + 1e-4 * 20 / 22.
  const double clear_weight = 1.0 - (1.0 + (-0.3 + 1e-4 * 20.0 / 22.0)) / 2.0;
  expect_rgb(floor_with({test::param("face_textures", VectorList{{0, 0, 1}, {1, 1, 1}})}), clear_weight * filter, 1e-7);
}

TEST(InteriorTexture, TheInnerSideWearsItAndTheOuterSideTheTexture) {
  // Ambient only, so each side shows its pigment's colour as it is.
  auto lit_by_ambient = [](description::Texture& t, Color5 c) {
    t.pigment.color = c;
    t.finish.ambient = Rgb(1);
    t.finish.diffuse = 0;
  };
  description::Scene s;
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Object ball = sphere({0, 0, 0}, 1, Color5{});
  lit_by_ambient(ball.texture.edit(), Color5{0, 1, 0, 0, 0});
  ball.interior_textured = true;
  lit_by_ambient(ball.interior_texture.edit(), Color5{1, 0, 0, 0, 0});
  s.objects.push_back(ball);
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  expect_rgb(centre(s), Rgb(0, 1, 0));  // outside: the texture
  s.camera = camera({0, 0, 0}, {0, 0, 1});
  expect_rgb(centre(s), Rgb(1, 0, 0));  // inside: the interior texture
  // Seen through a clear outer side, the far side is met from inside.
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  s.objects[0].texture.edit().pigment.color = Color5{1, 1, 1, 0, 1};
  s.objects[0].texture.edit().finish.ambient = Rgb(0);
  expect_rgb(centre(s), Rgb(1, 0, 0));
  // Without one, both sides wear the texture.
  s.objects[0].interior_textured = false;
  s.objects[0].texture.edit().pigment.color = Color5{0, 1, 0, 0, 0};
  s.objects[0].texture.edit().finish.ambient = Rgb(1);
  s.camera = camera({0, 0, 0}, {0, 0, 1});
  expect_rgb(centre(s), Rgb(0, 1, 0));
}

TEST(InteriorTexture, ACameraOutsideAnInverseClipObjectIsOutsideEverySolid) {
  // textures/interior_texture.pov: a ball clipped by an inverse box that
  // holds the camera. The box has no interior of its own, so camera rays
  // start in the atmosphere and the fog is drawn (it was not: the camera
  // counted as inside the inverse box, a solid).
  description::Scene s;
  s.camera = camera({0, 0, -5}, {0, 0, 0});
  description::Fog fog;
  fog.distance = 1.0;
  fog.color = Color5{1, 1, 1, 0, 0};
  s.fogs.push_back(fog);
  description::Object ball = sphere({10, 0, 0}, 1, Color5{0, 0, 0, 0, 0});
  description::Object clip;
  clip.shape = test::call("box", {test::param("corner1", Vec3{9.5, -2, -2}), test::param("corner2", Vec3{10.5, 2, 2})});
  clip.inverse = true;
  ball.clipped_by.push_back(clip);
  s.objects.push_back(ball);
  expect_rgb(centre(s), Rgb(1, 1, 1), 1e-6);  // the sky through a thick white fog
}

TEST(Fog, FillsHollowObjectsButNotSolidOnes) {
  // POV-Ray 3.7 "Hollow": fog (and media) fill a hollow object's inside; a
  // solid one's inside is not atmosphere. The centre ray crosses 4 of air,
  // 2 of a clear unit sphere, then 2 of air to a black wall: a constant
  // white fog of distance 4 leaves exp(-6/4) of the wall's black through a
  // solid sphere, exp(-8/4) through a hollow one.
  auto through = [](bool hollow) {
    description::Scene s;
    s.camera = camera({0, 0, -5}, {0, 0, 0});
    description::Fog fog;
    fog.distance = 4.0;
    fog.color = Color5{1, 1, 1, 0, 0};
    s.fogs.push_back(fog);
    description::Object wall = plane({0, 0, -1}, -3, rgb(0, 0, 0));
    dark(wall.texture.edit().finish);
    s.objects.push_back(wall);
    description::Object glass = sphere({0, 0, 0}, 1, Color5{1, 1, 1, 0, 1});
    dark(glass.texture.edit().finish);
    glass.hollow = hollow;
    s.objects.push_back(glass);
    return centre(s);
  };
  expect_rgb(through(false), Rgb(1.0 - std::exp(-6.0 / 4.0)), 1e-6);
  expect_rgb(through(true), Rgb(1.0 - std::exp(-8.0 / 4.0)), 1e-6);
}

TEST(InteriorTexture, CsgChildrenWithoutOneInheritTheirParents) {
  description::Scene s;
  s.camera = camera({0, 0, 0}, {0, 0, 1});
  s.background = Color5{kBackground.x, kBackground.y, kBackground.z, 0, 0};
  description::Object group;
  group.kind = description::ObjectKind::Union;
  group.children.push_back(sphere({0, 0, 0}, 1, Color5{}));
  group.textured = true;
  group.texture.edit().pigment.color = Color5{0, 0, 1, 0, 0};
  group.texture.edit().finish.ambient = Rgb(1);
  group.texture.edit().finish.diffuse = 0;
  group.interior_textured = true;
  group.interior_texture = *group.texture;
  group.interior_texture.edit().pigment.color = Color5{1, 1, 0, 0, 0};
  s.objects.push_back(group);
  expect_rgb(centre(s), Rgb(1, 1, 0));
}

}  // namespace
}  // namespace vermeer

namespace vermeer {
namespace {

PluginObject<Light> make_light(const std::string& keyword, std::vector<Parameter> extra) {
  std::vector<Parameter> ps{test::param("location", Vec3{0, 10, 0}), test::param("color", rgb(1, 0.5, 0.25))};
  for (auto& p : extra) ps.push_back(std::move(p));
  return plugins().create_light(test::call(keyword, std::move(ps)));
}

/// A point on the floor at `degrees` from straight below the light.
Vec3 at_angle(double degrees) { return {10 * std::tan(degrees * kPi / 180), 0, 0}; }

TEST(Lights, SpotlightIsFullInsideRadiusSmoothToFalloffAndDarkBeyond) {
  auto spot = make_light("spotlight", {test::param("point_at", Vec3{0, 0, 0}), test::param("radius", 10.0),
                                       test::param("falloff", 30.0)});
  LightSample s;
  ASSERT_TRUE(spot->sample(at_angle(5), Vec2{0.5}, s));
  EXPECT_NEAR(s.radiance.x, 1.0, 1e-12);
  EXPECT_NEAR(s.radiance.y, 0.5, 1e-12);
  EXPECT_EQ(s.position, Vec3(0, 10, 0));
  // Between: POV-Ray's cubic spline of the cosine between the two cones.
  const double lo = std::cos(30 * kPi / 180), hi = std::cos(10 * kPi / 180), c = std::cos(20 * kPi / 180);
  const double t = (c - lo) / (hi - lo);
  ASSERT_TRUE(spot->sample(at_angle(20), Vec2{0.5}, s));
  EXPECT_NEAR(s.radiance.x, (3 - 2 * t) * t * t, 1e-12);
  EXPECT_FALSE(spot->sample(at_angle(40), Vec2{0.5}, s));
}

TEST(Lights, SpotlightTightnessRaisesTheCosine) {
  auto spot = make_light("spotlight", {test::param("point_at", Vec3{0, 0, 0}), test::param("radius", 60.0),
                                       test::param("falloff", 70.0), test::param("tightness", 10.0)});
  LightSample s;
  ASSERT_TRUE(spot->sample(at_angle(25), Vec2{0.5}, s));
  EXPECT_NEAR(s.radiance.x, std::pow(std::cos(25 * kPi / 180), 10.0), 1e-12);
}

TEST(Lights, FadeIsTwoOverOnePlusDistanceRatioToThePower) {
  auto light = make_light("point", {test::param("fade_distance", 5.0), test::param("fade_power", 2.0)});
  LightSample s;
  ASSERT_TRUE(light->sample(Vec3{0, 0, 0}, Vec2{0.5}, s));  // 10 away: 2 / (1 + 4)
  EXPECT_NEAR(s.radiance.x, 0.4, 1e-12);
  ASSERT_TRUE(light->sample(Vec3{0, 5, 0}, Vec2{0.5}, s));  // at fade_distance: its own colour
  EXPECT_NEAR(s.radiance.x, 1.0, 1e-12);
  // fade_power 0 turns fading off.
  auto plain = make_light("point", {test::param("fade_distance", 5.0)});
  ASSERT_TRUE(plain->sample(Vec3{0, 0, 0}, Vec2{0.5}, s));
  EXPECT_NEAR(s.radiance.x, 1.0, 1e-12);
}

TEST(Lights, ParallelRaysAllRunAlongTheLightsDirection) {
  auto light = make_light("point", {test::param("parallel", true), test::param("point_at", Vec3{0, 0, 0})});
  LightSample s;
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{7, 1, -3}, Vec3{-20, 2, 40}}) {
    ASSERT_TRUE(light->sample(p, Vec2{0.5}, s));
    // Straight up from the point, to the plane through the light.
    EXPECT_NEAR(s.position.x, p.x, 1e-12);
    EXPECT_NEAR(s.position.z, p.z, 1e-12);
    EXPECT_NEAR(s.position.y, 10, 1e-12);
  }
}

}  // namespace
}  // namespace vermeer
