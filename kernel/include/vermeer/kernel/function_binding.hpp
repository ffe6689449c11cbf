#pragma once
// Binding a user function to the renderer (POV-Ray 3.7 "User-Defined
// Functions"): its pigment reads (`function { pigment { ... } }` read as
// `F(x, y, z).red`, pattern functions, pigment_pattern) are described by
// the language as pigments; the kernel compiles those pigments and hands
// the function a copy with an evaluator per read, and the scene's noise
// generator for f_noise3d, so a plugin (an isosurface) - or the language,
// calling a pattern function while it parses - runs it as any other program.

#include <vermeer/description/scene.hpp>
#include <vermeer/function.hpp>

namespace vermeer {

/// A copy of `f` whose pigment reads evaluate their pigments, compiled with
/// the scene's settings (nested pigment functions bound in turn), and whose
/// noise generator is the scene's; `f` itself when nothing changes or it is null.
FunctionRef bind_function(const FunctionRef& f, const description::GlobalSettings& globals);

}  // namespace vermeer
