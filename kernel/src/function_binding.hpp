#pragma once
// Binding a user function's pigment reads (POV-Ray 3.7 "User-Defined
// Functions": `function { pigment { ... } }` read as `F(x, y, z).red`):
// the language describes which pigment each Read opcode reads; the kernel
// compiles those pigments and hands the function a copy with an evaluator
// per read, so a plugin (an isosurface) runs it as any other program.

#include <vermeer/description/scene.hpp>
#include <vermeer/function.hpp>

namespace vermeer {

/// A copy of `f` whose pigment reads evaluate their pigments, compiled with
/// the scene's settings (nested pigment functions bound in turn); `f` itself
/// when it reads none or is null.
FunctionRef bind_function(const FunctionRef& f, const description::GlobalSettings& globals);

}  // namespace vermeer
