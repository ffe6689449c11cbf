// reference: psnr 90 ssim 0.9999 args +A0.3 -J
// Adaptive antialiasing (POV-Ray's method 1) without jitter, so both
// renderers take the same supersamples.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> angle 40 }
light_source { <-3, 6, -4> color White }
box { <-1, 0, -1>, <1, 0.2, 1> rotate <0, 20, 0> pigment { color rgb <0.9, 0.2, 0.1> } finish { phong 0.6 } }
sphere { <0, 1, 0>, 0.7 pigment { color rgb <0.1, 0.4, 0.9> } finish { reflection 0.3 phong 0.8 } }
#declare I = 0;
#while (I < 12)
  sphere { <-2.4 + I * 0.44, 0.15, -1.2>, 0.12 pigment { color rgb <1, 1, I / 12> } }
  #declare I = I + 1;
#end
plane { y, 0 pigment { color rgb 0.75 } }
background { color rgb <0.2, 0.3, 0.5> }
