#pragma once
// Which effects a scene calls for, decided once after the scene is built
// and before rendering (DESIGN-NOTES 7). The integrator picks its code path
// from the plan; an effect that is off costs no per-ray branch.

#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer {

enum class Effect { Shadows, Reflection, Refraction, Antialiasing, DepthOfField, AreaShadows, MotionBlur, Glossy, Dispersion };

struct EffectDecision {
  Effect effect;
  bool enabled = false;
  std::string reason;                 ///< why on or off, in words
  std::vector<SourceLocation> cause;  ///< the scene places that call for it
};

struct EffectPlan {
  std::vector<EffectDecision> decisions;
  bool enabled(Effect e) const {
    for (const auto& d : decisions)
      if (d.effect == e) return d.enabled;
    return false;
  }
};

const char* to_string(Effect effect);

}  // namespace vermeer
