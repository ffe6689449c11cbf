// reference: psnr 80 ssim 0.9999
// CSG: difference, intersection, merge, union (split), inverse, clipped_by,
// bounded_by, and texture inheritance (a CSG's texture goes to the children
// that have none).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.8, 0> }
light_source { <-6, 12, -8> color White }
plane { y, 0 pigment { color rgb 0.7 } }
#declare Hole = cylinder { <0, 0, -2>, <0, 0, 2>, 0.45 };
difference {
  box { -0.8, 0.8 }
  object { Hole }
  object { Hole rotate 90*y }
  object { Hole rotate 90*x pigment { color Yellow } }
  pigment { color Red }
  rotate <0, 30, 0> translate <-3, 0.8, 0>
}
intersection {
  sphere { <-0.4, 0, 0>, 1 }
  sphere { <0.4, 0, 0>, 1 pigment { color Green } }
  pigment { color Blue }
  rotate 60*y translate <-0.5, 1, -2>
}
merge {
  sphere { <0, 0, 0>, 0.7 }
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.3 }
  pigment { color Orange } finish { phong 0.7 }
  translate <1.8, 0.7, -2.5>
}
union {
  torus { 0.6, 0.2 }
  sphere { 0, 0.4 pigment { color White } }
  pigment { color Magenta }
  rotate -60*x translate <0.8, 1, 1>
}
sphere { 0, 1 clipped_by { plane { y, 0.3 } } pigment { color Cyan } translate <3.3, 1, 0.5> }
intersection {
  box { -1, 1 }
  sphere { 0, 1.3 inverse }
  pigment { color rgb <0.6, 0.3, 0.9> }
  scale 0.6 rotate <20, 40, 0> translate <-1.5, 0.6, 2.2>
}
sphere { 0, 0.6 bounded_by { box { <-0.7, -0.7, -0.7>, <0.7, 0.7, 0.7> } } pigment { color rgb <0.9, 0.9, 0.3> } translate <2.8, 0.6, -4> }
