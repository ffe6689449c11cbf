// reference: psnr 53 ssim 0.999
// isosurfaces over functions.inc's internal functions, with the
// parameters of POV-Ray's own templates (Isosurfaces_by_function_inc):
// f_helix1, f_torus2, f_spiral, f_heart, f_pillow, f_comma and f_blob.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7.5> look_at <0, 0.3, 0> angle 52 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1.6 pigment { checker color rgb 0.9 color rgb 0.5 } }
#declare Lo = <-1, -1, -1>;
isosurface { function { f_helix1(x, y, z, 2, 5, 0.12, 0.7, 1, 1, 0) } contained_by { box { Lo, -Lo } } max_gradient 8
  pigment { color rgb <1, 0.9, 0.5> } finish { phong 0.3 } translate <-2.4, 1.1, 0> }
isosurface { function { f_torus2(x, y, z, -0.75, 0.65, 0.2) } contained_by { box { Lo, -Lo } } threshold 0.16
  max_gradient 12 pigment { color rgb <1, 0.05, 0.2> } finish { phong 0.5 } rotate <-40, 20, 0> translate <0, 1.1, 0> }
isosurface { function { f_spiral(x, y, z, 0.2, 0.06, 0.9, 0, 0, 0.75) } contained_by { sphere { 0, 1 } }
  max_gradient 5 pigment { color rgb <1, 0.75, 0> } finish { phong 0.5 } rotate <-60, 0, 0> translate <2.4, 1.1, 0> }
isosurface { function { f_heart(x, y, z, -0.15) } accuracy 0.0001 max_gradient 100
  contained_by { box { <-1.1, -1.5, -1.1>, <1.1, 1.22, 1.5> } }
  pigment { color rgb <1, 0.7, 0.1> } finish { phong 1 } scale 0.7 rotate <-90, 150, 0> translate <-2.4, -0.7, 0> }
isosurface { function { f_pillow(x, y, z, 0.26) } contained_by { box { Lo * 1.5, -Lo * 1.5 } } max_gradient 18
  pigment { color rgb <0.9, 0.45, 0.7> } finish { phong 0.7 } rotate <0, 25, 0> scale 0.65 translate <-0.8, -0.6, 0> }
isosurface { function { f_comma(x, y, z, 1.2) } contained_by { box { Lo, -Lo } } max_gradient 4
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.5 } rotate <-50, 0, 0> translate <0.9, -0.8, -0.4> }
isosurface { function { f_blob(x, y, z, 0.9, 1, 1.6, 1, 1.4) + 0.4 } contained_by { box { Lo, -Lo } } max_gradient 6
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 } translate <2.5, -0.8, 0> }
