// reference: psnr 50 ssim 0.999
// Phong and specular highlights, brilliance, roughness.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -7> look_at <0, 1, 0> }
light_source { <-3, 8, -6> color White }
sphere { <-2.2, 1, 0>, 1 pigment { Blue } finish { phong 0.9 phong_size 20 } }
sphere { <0, 1, 0>, 1 pigment { Green } finish { specular 0.8 roughness 0.01 diffuse 0.7 } }
sphere { <2.2, 1, 0>, 1 pigment { Orange } finish { brilliance 4 diffuse 0.9 ambient 0.05 } }
plane { y, 0 pigment { color White } finish { diffuse 0.5 } }
background { color rgb <0.1, 0.1, 0.2> }
