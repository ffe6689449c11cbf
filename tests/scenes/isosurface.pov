// reference: psnr 60 ssim 0.999
// isosurface: a user function with declared values, functions.inc's
// f_sphere and f_rounded_box, contained_by box and sphere, threshold, open,
// max_gradient; in a difference.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
#declare R = 0.8;
#declare Blobby = function { x*x + y*y + z*z - R*R + 0.3*sin(6*x)*sin(6*y) }
isosurface { function { Blobby(x, y, z) } contained_by { box { -1.2, 1.2 } } max_gradient 4
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.5 } translate <-2.2, 0.2, 0> }
isosurface { function { f_rounded_box(x, y, z, 0.2, 0.8, 0.5, 0.6) } contained_by { box { -1, 1 } }
  pigment { color rgb <0.3, 0.8, 0.4> } rotate <0, 30, 0> translate <0, -0.45, 0> }
isosurface { function { f_sphere(x, y, z, 1) - 0.15 } threshold -0.15 contained_by { sphere { 0, 0.7 } }
  pigment { color rgb <0.4, 0.5, 1> } translate <2.1, 0, 0> }
isosurface { function { y - 0.2*sin(4*x) } open contained_by { box { <-0.8, -0.5, -0.5>, <0.8, 0.5, 0.5> } } max_gradient 1.5
  pigment { color rgb <0.9, 0.9, 0.3> } translate <0, 1.3, 1.5> }
difference {
  box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> }
  isosurface { function { x*x + z*z - 0.09 } contained_by { box { -1, 1 } } max_gradient 2 }
  pigment { color rgb <0.9, 0.3, 0.3> } rotate <0, 20, 0> translate <1.9, -0.5, -1.7>
}
