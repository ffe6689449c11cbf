#pragma once
#include "scene_builder.hpp"

#include <vermeer/kernel/effect_plan.hpp>
#include <vermeer/kernel/renderer.hpp>

namespace vermeer {

/// Decides once, after the scene is built, which effects the render
/// simulates, why, and which scene places call for each (DESIGN-NOTES 7).
EffectPlan plan_effects(const description::Scene& scene, const BuiltScene& built, const RenderOptions& options);

}  // namespace vermeer
