// reference: psnr 50 ssim 0.999
// Boxes moved by translate, rotate and scale; #declare of floats and vectors.
#version 3.7;
#include "colors.inc"
#declare Height = 1.5;
#declare Spin = <0, 35, 0>;
#declare Left = <-2, 0, 0>;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.5, 0> }
light_source { <-5, 10, -8> color White }
box { <-0.5, 0, -0.5>, <0.5, Height, 0.5> rotate Spin translate Left pigment { color Red } }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> scale <2, 0.5, 1> rotate <30, 0, 20> translate <1.5, 1, 0> pigment { color Yellow } }
sphere { 0, 1 scale <0.5, 1, 0.5> translate <0, 1, 1.5> pigment { color Cyan } }
plane { y, 0 pigment { color rgb 0.6 } }
