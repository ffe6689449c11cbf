// reference: psnr 50 ssim 0.999
// Mirror reflection (float and colour forms) with max_trace_level.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> }
light_source { <3, 7, -4> color White }
sphere { <-1.1, 1, 0>, 1 pigment { color rgb 0.1 } finish { reflection 0.8 phong 0.5 } }
sphere { <1.1, 1, 0>, 1 pigment { color Gold } finish { reflection rgb <0.6, 0.5, 0.2> diffuse 0.4 } }
box { <-4, 0, 2>, <4, 3, 2.2> pigment { color rgb <0.8, 0.3, 0.3> } }
plane { y, 0 pigment { color rgb <0.4, 0.6, 0.4> } finish { reflection 0.2 } }
background { color SkyBlue }
