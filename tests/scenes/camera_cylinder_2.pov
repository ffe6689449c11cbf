// reference: psnr 50 ssim 0.999
// The cylinder 2 projection (a camera plugin) on a ring of coloured objects.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { cylinder 2 location <0, 1.5, -1> look_at <0, 1.2, 1> angle 150 }
light_source { <-4, 8, -6> color White }
#declare I = 0;
#while (I < 10)
  sphere { <3, 0.6, 0>, 0.6 rotate <0, I * 36, 0> pigment { color rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(I), I / 10> } }
  #declare I = I + 1;
#end
box { <-0.5, 0, 1.5>, <0.5, 2, 2.5> pigment { checker color rgb <0.9, 0.8, 0.3> color rgb <0.2, 0.3, 0.6> scale 0.3 } }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.4 } }
background { color rgb <0.3, 0.4, 0.7> }
