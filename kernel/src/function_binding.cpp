#include "function_binding.hpp"

#include "pigment.hpp"

#include <map>
#include <memory>

namespace vermeer {
namespace {

/// One component of a compiled pigment at the function's point, which is
/// the pigment's own space (Compute_Pigment at the point the function is
/// called with; fncode.cpp's member access for the components, gray by
/// POV-Ray's GREY_SCALE weights 0.297, 0.589, 0.114).
class PigmentComponent final : public FunctionSource {
 public:
  PigmentComponent(std::shared_ptr<const CompiledPigment> pigment, FunctionPigmentRead::Component component)
      : pigment_(std::move(pigment)), component_(component) {}

  double operator()(double x, double y, double z) const noexcept override {
    if (component_ == FunctionPigmentRead::PatternValue) {
      // f_pattern: Warp_EPoint then Evaluate_TPat at the point in pattern space.
      const auto& pattern = pigment_->pattern;
      return pattern ? shaped_pattern_value(pattern->pigment, pattern->pattern_point(Vec3(x, y, z), Vec2(0.0))) : 0.0;
    }
    const Color5 c = pigment_->at(Vec3(x, y, z));
    switch (component_) {
      case FunctionPigmentRead::Red: return c.red;
      case FunctionPigmentRead::Green: return c.green;
      case FunctionPigmentRead::Blue: return c.blue;
      case FunctionPigmentRead::Filter: return c.filter;
      case FunctionPigmentRead::Transmit: return c.transmit;
      case FunctionPigmentRead::Gray: return 0.297 * c.red + 0.589 * c.green + 0.114 * c.blue;
      case FunctionPigmentRead::PatternValue: break;
    }
    return 0.0;
  }

 private:
  std::shared_ptr<const CompiledPigment> pigment_;
  FunctionPigmentRead::Component component_;
};

}  // namespace

FunctionRef bind_function(const FunctionRef& f, const description::GlobalSettings& globals) {
  if (!f) return f;
  // f_noise3d draws the scene's noise (fnintern.cpp reads the scene's
  // noise generator).
  const bool generator_differs = f->noise_generator != globals.noise_generator;
  if (f->pigment_reads.empty() && !generator_differs) return f;
  auto bound = std::make_shared<Function>(*f);
  bound->noise_generator = globals.noise_generator;
  if (f->pigment_reads.empty()) return bound;
  bound->sources.clear();
  // Reads of one pigment (.red, .green, .blue of the same function) share
  // its compiled form.
  std::map<const description::Pigment*, std::shared_ptr<const CompiledPigment>> compiled;
  for (const auto& read : f->pigment_reads) {
    std::shared_ptr<const CompiledPigment>& pigment = compiled[read.pigment.get()];
    if (!pigment)
      pigment = std::make_shared<const CompiledPigment>(read.pigment ? compile_pigment(*read.pigment, globals)
                                                                     : CompiledPigment{});
    bound->sources.push_back(std::make_shared<const PigmentComponent>(pigment, read.component));
  }
  return bound;
}

}  // namespace vermeer
