// test_ball: a primitive for the loader's tests. Positional center and
// radius, a named int, a flag, a colour and a string, so that every typed
// lookup is exercised from the plugin's side. It records what it read and
// counts its objects; the tests reach both through extra exported C
// functions.

#include <vermeer/plugin.hpp>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>

namespace {

// Atomic and locked: the registry's tests create objects from several
// threads at once.
std::atomic<int> live_objects{0};
std::atomic<int> created_objects{0};
std::mutex last_seen_mutex;
std::string last_seen;

const vm_param_decl kParams[] = {
    vermeer::required("center", VM_PARAM_VECTOR, "centre of the ball", vermeer::Positional),
    vermeer::with_default("radius", 1.0, "radius of the ball", VM_PARAM_FLOAT, vermeer::Positional),
    vermeer::with_default("depth", 3.0, "a whole number", VM_PARAM_INT),
    vermeer::flag("hollow", "a flag"),
    vermeer::with_default("tint", vermeer::Color5{0.5, 0.25, 0, 0, 0}, "a colour"),
    vm_param_decl{"label", VM_PARAM_STRING, 0, 0, {0, 0, 0, 0, 0}, "plain", "a string"},
};

class TestBall final : public vermeer::Primitive {
 public:
  explicit TestBall(const vermeer::ParameterMap& p) : center_(p.get_vector("center")), radius_(p.get_float("radius")) {
    const int depth = p.get_int("depth");
    const bool hollow = p.get_bool("hollow");
    const vermeer::Color5 tint = p.get_color("tint");
    const std::string label = p.get_string("label");
    std::string given;
    for (const char* name : {"center", "radius", "depth", "hollow", "tint", "label"})
      if (p.given(name)) {
        if (!given.empty()) given += ',';
        given += name;
      }
    char text[512];
    std::snprintf(text, sizeof text,
                  "center=<%g,%g,%g> radius=%g depth=%d hollow=%d tint=<%g,%g,%g,%g,%g> label=%s given=%s", center_.x,
                  center_.y, center_.z, radius_, depth, hollow ? 1 : 0, tint.red, tint.green, tint.blue, tint.filter,
                  tint.transmit, label.c_str(), given.c_str());
    {
      std::lock_guard lock(last_seen_mutex);
      last_seen = text;
    }
    ++live_objects;
    ++created_objects;
  }
  ~TestBall() override { --live_objects; }

  vermeer::Bounds3 bounds() const override {
    return {center_ - vermeer::Vec3(radius_), center_ + vermeer::Vec3(radius_)};
  }
  bool intersect(const vermeer::Ray&, double, double, vermeer::SurfaceHit&) const noexcept override { return false; }
  bool inside(const vermeer::Vec3& point) const noexcept override { return glm::length(point - center_) < radius_; }

 private:
  vermeer::Vec3 center_;
  double radius_;
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(TestBall, "test_ball", "a ball for the loader's tests", kParams)

extern "C" __attribute__((visibility("default"))) int test_ball_live_objects(void) { return live_objects; }
extern "C" __attribute__((visibility("default"))) int test_ball_created_objects(void) { return created_objects; }
// Valid until the next object is built; the tests read it in between.
extern "C" __attribute__((visibility("default"))) const char* test_ball_last_seen(void) {
  std::lock_guard lock(last_seen_mutex);
  return last_seen.c_str();
}
