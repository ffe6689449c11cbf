// reference: psnr 90 ssim 0.9999
// Cylinder, cone (closed and open), torus, disc with a hole: POV-Ray's
// syntax and defaults.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> }
light_source { <-6, 10, -8> color White }
light_source { <6, 6, -4> color rgb 0.4 }
plane { y, 0 pigment { color rgb 0.7 } }
cylinder { <-3, 0, 0>, <-3, 2, 0>, 0.7 pigment { color Red } finish { phong 0.6 } }
cylinder { <-1.2, 0.5, -1.5>, <-0.2, 0.5, -2.5>, 0.4 open pigment { color Orange } }
cone { <0, 0, 0>, 1, <0, 2, 0>, 0.2 pigment { color Green } }
cone { <3, 0, 0>, 0.2, <3, 2, 0>, 0.8 open pigment { color Yellow } }
torus { 1, 0.3 rotate <70, 0, 20> translate <1.5, 1.4, -2.2> pigment { color Blue } finish { specular 0.5 } }
disc { <-2, 0.01, -3>, y, 0.8, 0.3 pigment { color Magenta } }
disc { <2.7, 1.2, 1.5>, <0, 1, -1>, 1 pigment { color Cyan } }
