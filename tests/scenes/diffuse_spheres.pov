// reference: psnr 50 ssim 0.999
// Diffuse spheres on a plane under one point light: ambient, diffuse,
// shadows, named colours from colors.inc.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <4, 6, -5> color White }
sphere { <-1.3, 1, 0>, 1 pigment { color Red } }
sphere { <1.3, 0.7, -0.5>, 0.7 pigment { color rgb <0.2, 0.5, 1.0> } }
plane { y, 0 pigment { color Gray70 } }
