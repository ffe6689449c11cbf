// reference: psnr 50 ssim 0.999
// Shadowless and coloured lights, ambient (float and colour),
// global ambient_light, background.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1.0> }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <-4, 5, -4> color rgb <1.0, 0.6, 0.6> }
light_source { <4, 5, -4> color rgb <0.4, 0.4, 1.0> shadowless }
sphere { <-1.2, 1, 0>, 1 pigment { color White } finish { ambient 0.3 } }
sphere { <1.2, 1, 0>, 1 pigment { color White } finish { ambient rgb <0.4, 0.1, 0.1> diffuse 0.5 } }
plane { y, 0 pigment { color rgb 0.8 } }
background { color rgb <0.3, 0.2, 0.1> }
