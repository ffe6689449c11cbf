// reference: psnr 90 ssim 0.9999
// polygon: sub-polygons closed by repeating their first point, a hole
// (even-odd), 2D points (z = 0), a tilted 3D polygon, shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
polygon { 10,
  <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,
  <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>
  pigment { color rgb <1, 0.6, 0.2> } rotate <0, 20, 0> translate <-2, 0.3, 0.5> }
polygon { 12,
  <0, 0>, <1, 0>, <1, 1>, <0, 0>,
  <0.2, 1.2>, <1.2, 1.2>, <0.7, 2>, <0.2, 1.2>,
  <-1, 0>, <-0.2, 0>, <-0.6, 1.5>, <-1, 0>
  pigment { color rgb <0.3, 0.8, 0.4> } translate <0.2, -0.8, 0> }
polygon { 4, <2, -1, -1>, <3.5, -1, 0.5>, <2.5, 1.2, 0.8>, <2, -1, -1>
  pigment { color rgb <0.4, 0.5, 1> } }
