// reference: psnr 50 ssim 0.999
// The perspective camera's angle, right, up and sky vectors.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera {
  location <1, 3, -5>
  sky <0.3, 1, 0>
  right x * 4/3
  up y
  angle 50
  look_at <0, 0.5, 0>
}
light_source { <2, 10, -3> color White }
sphere { <0, 1, 0>, 1 pigment { color Magenta } }
box { <-3, 0, 1>, <-2, 2, 2> pigment { color Green } }
plane { y, 0 pigment { color rgb <0.7, 0.7, 0.5> } }
