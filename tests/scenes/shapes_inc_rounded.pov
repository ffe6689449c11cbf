// reference: psnr 55 ssim 0.999
// shapes.inc's Round_Box and Round_Cylinder open their merge or union
// inside an #if (`#if (UseMerge) merge { #else union { #end`): POV-Ray's
// directives work on tokens, and so must ours. Glass shows merge (no inner
// surfaces) against union (inner surfaces).
#version 3.7;
#include "colors.inc"
#include "shapes.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> }
light_source { <-5, 10, -6> color White }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.4 } }
#declare Glass = texture { pigment { rgbf <0.9, 1, 0.9, 0.8> } finish { phong 0.6 } };
object { Round_Box(<-1, 0, -1>, <1, 1.6, 1>, 0.3, yes) texture { Glass } translate -2.6*x }
object { Round_Box(<-1, 0, -1>, <1, 1.6, 1>, 0.3, no) texture { Glass } }
object { Round_Cylinder(<0, 0, 0>, <0, 1.8, 0>, 0.9, 0.25, yes) pigment { color Orange } translate 2.6*x }
// The same at the top level of a scene, the block closed in a second #if.
#declare Filled = 1;
#if (Filled) merge { #else union { #end
  sphere { <0, 0.5, 0>, 0.5 }
  box { <-0.3, 0, -0.3>, <0.3, 1.3, 0.3> }
  translate <-1.3, 0, -2.5>
#if (Filled) pigment { color Red } } #end
