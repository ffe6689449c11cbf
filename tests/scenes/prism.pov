// reference: psnr 90 ssim 0.9999
// prism: linear (two sub-curves: a square with a square hole, closed by
// repeating each first point), quadratic, cubic and bezier splines, open,
// the heights in either order, in an intersection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.2, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
prism { linear_sweep linear_spline 0, 1, 10,
  <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,
  <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>
  pigment { color rgb <1, 0.6, 0.2> } translate <-2.2, -1, 0.5> }
prism { quadratic_spline 0.8, -0.2, 7,
  <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>, <0, 1>
  pigment { color rgb <0.3, 0.8, 0.4> } translate <0, -0.8, 1.5> }
prism { cubic_spline -1, 0, 8,
  <0, 0.8>, <1, 0>, <0.3, -0.6>, <-1, -0.2>, <-0.4, 0.9>, <1, 0>, <0.3, -0.6>, <-1, -0.2>
  pigment { color rgb <0.4, 0.5, 1> } rotate <0, 20, 0> translate <2.2, 0, 0.5> }
prism { bezier_spline 0, 0.6, 8,
  <0, 0>, <1, 0>, <1, 1>, <0, 1>,  <0, 1>, <-1, 1>, <-1, 0>, <0, 0>
  open pigment { color rgb <0.9, 0.9, 0.3> } translate <-1, -1, -1.8> }
intersection {
  prism { -1, 1, 4, <-1, -1>, <1, -1>, <0, 1>, <-1, -1> }
  sphere { 0, 0.9 }
  pigment { color rgb <0.9, 0.3, 0.3> } rotate <0, -30, 0> translate <1.5, -0.3, -1.8>
}
