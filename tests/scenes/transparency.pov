// reference: psnr 50 ssim 0.999
// Filtered and transmitted light through rgbf/rgbt pigments (ior 1).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <2, 8, -6> color White }
box { <-3, 0, 2>, <3, 3, 2.5> pigment { color rgb <0.9, 0.8, 0.3> } }
sphere { <-1.2, 1, 0>, 1 pigment { color rgbf <1, 0.3, 0.3, 0.7> } }
sphere { <1.2, 1, 0>, 1 pigment { color rgbt <0.3, 0.3, 1, 0.6> } }
plane { y, 0 pigment { color rgb 0.5 } }
