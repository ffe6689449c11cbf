// reference: psnr 50 ssim 0.999
// The omnimax projection (a camera plugin) on a ring of coloured objects.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { omnimax location <0, 1.5, -3> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color White }
#declare I = 0;
#while (I < 10)
  sphere { <3, 0.6, 0>, 0.6 rotate <0, I * 36, 0> pigment { color rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(I), I / 10> } }
  #declare I = I + 1;
#end
box { <-0.5, 0, -0.5>, <0.5, 2, 0.5> pigment { color rgb <0.9, 0.8, 0.3> } }
plane { y, 0 pigment { color rgb 0.7 } }
background { color rgb <0.3, 0.4, 0.7> }
