// reference: psnr 95 ssim 0.999
// The function pattern ("Function as pattern"): declared and inline
// functions as pigments, with colour maps, and as a normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
#declare F = function { sin(x * 3) * cos(z * 3) }
plane { y, 0 pigment { function { abs(sin(x) * cos(z)) * 1.5 } color_map { [0 rgb 1] [1 rgb <0.2, 0.3, 0.5>] } } }
sphere { 0, 1 pigment { function { F(x, y, z) * 0.5 + 0.5 } } translate <-2, 1, 0> }
sphere { 0, 1 pigment { function { sqrt(x*x + y*y) * 0.9 } color_map { [0 rgb <1,0,0>] [1 rgb 1] } } translate <0.5, 1, 0> }
sphere { 0, 1 pigment { rgb 0.8 } normal { function { sin(x * 8) * sin(y * 8) * 0.5 + 0.5 } 0.8 } translate <2.8, 1, 0> }
