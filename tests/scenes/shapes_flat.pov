// reference: psnr 52 ssim 0.999
// Triangle, smooth_triangle, quadric (clipped to a box), superellipsoid.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> }
light_source { <-5, 10, -10> color White }
plane { y, 0 pigment { color rgb 0.6 } }
triangle { <-4, 0, 0>, <-2, 0, 1>, <-3, 2.5, 0> pigment { color Red } }
smooth_triangle { <-1.5, 0.2, -1>, <-1, 0, -1>, <0, 0.2, -1.5>, <1, 0, -1>, <-0.75, 2, -1>, <0, 1, -1>
  pigment { color Orange } finish { phong 0.8 } }
quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 scale <0.8, 1, 0.8> translate <1.2, 1, 0> pigment { color Green } finish { phong 0.5 } }
superellipsoid { <0.3, 0.3> scale 0.8 rotate <0, 30, 0> translate <3.2, 0.8, 0> pigment { color Blue } }
superellipsoid { <1, 0.2> scale 0.6 translate <0.5, 0.6, -2.5> pigment { color Yellow } }
superellipsoid { <2.5, 2.5> scale 0.6 translate <-2, 0.6, -2.5> pigment { color Cyan } }
