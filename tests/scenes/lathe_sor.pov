// reference: psnr 90 ssim 0.9999
// lathe with each spline (linear washer, quadratic, cubic, bezier) and
// sor (closed, and open seen from above), one lathe cut open by a box in
// a difference; shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 60 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
lathe { linear_spline 5, <0.5, 0>, <1, 0>, <1.2, 1>, <0.5, 1>, <0.5, 0>
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.5 } translate <-3, -1, 1> }
lathe { quadratic_spline 5, <0.3, -0.5>, <0, 0>, <1, 0.3>, <0.6, 1>, <0, 1.2>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.5 } translate <-1, -1, 1.5> }
lathe { cubic_spline 7, <0, -0.3>, <0, 0>, <1, 0.2>, <0.4, 0.6>, <0.9, 1>, <0, 1.3>, <0, 1.6>
  sturm pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 } translate <1, -1, 1.5> }
difference {
  lathe { bezier_spline 8, <0, 0>, <1.5, 0>, <0.2, 1>, <0.8, 1.5>, <0.8, 1.5>, <0.6, 1.8>, <0.3, 2>, <0, 2> }
  box { <-2, 0.5, -2>, <0, 3, 0> }
  pigment { color rgb <0.9, 0.3, 0.3> } finish { phong 0.5 } rotate <0, 30, 0> translate <3, -1, 1>
}
sor { 6, <0.5, -0.5>, <0.8, 0>, <1.2, 0.7>, <0.4, 1.5>, <0.6, 2>, <0.3, 2.5>
  pigment { color rgb <0.9, 0.9, 0.3> } finish { phong 0.5 } scale 0.7 translate <-1.6, -1, -1.5> }
sor { 5, <0.2, -1>, <0.9, 0>, <0.5, 0.6>, <0.7, 1.2>, <0.9, 2> open
  pigment { color rgb <0.8, 0.4, 0.9> } finish { phong 0.5 } translate <1.4, -1, -1.5> }
