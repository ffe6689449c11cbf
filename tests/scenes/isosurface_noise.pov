// reference: psnr 50 ssim 0.999
// isosurface over functions.inc's noise: f_noise3d (the scene's noise
// generator), f_snoise3d, f_noise_generator and f_ridged_mf, and a pattern
// function (f_bozo's `function { pattern { ... } }` form) shaping a surface.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.2, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
#declare Lumps = function { pattern { bozo scale 0.4 } }
isosurface { function { f_sphere(x, y, z, 0.8) + f_noise3d(x * 3, y * 3, z * 3) * 0.5 } threshold 0.25
  contained_by { sphere { 0, 1.2 } } max_gradient 4
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.4 } translate <-2.1, 0.1, 0> }
isosurface { function { y + 0.4 - 0.8 * f_noise_generator(x * 2, 0, z * 2, 1) } contained_by { box { <-0.9, -1, -0.9>, <0.9, 0.6, 0.9> } }
  max_gradient 3 pigment { color rgb <0.3, 0.8, 0.4> } translate <0, -0.1, 0> }
isosurface { function { f_sphere(x, y, z, 0.7) - f_snoise3d(x * 4, y * 4, z * 4) * 0.12 } contained_by { sphere { 0, 1 } }
  max_gradient 4 pigment { color rgb <0.4, 0.5, 1> } translate <2.1, 0, 0> }
isosurface { function { y - 0.25 * f_ridged_mf(x, 0, z, 0.7, 2, 4, 1, 2, 2) } open
  contained_by { box { <-1.5, -0.3, -0.4>, <1.5, 0.9, 0.4> } } max_gradient 6
  pigment { color rgb <0.9, 0.9, 0.3> } translate <0, 0.9, 2.2> }
isosurface { function { f_sphere(x, y, z, 0.45) - Lumps(x, y, z) * 0.3 } contained_by { sphere { 0, 0.8 } } max_gradient 3
  pigment { color rgb <0.9, 0.3, 0.3> } translate <1.4, -0.4, -1.6> }
