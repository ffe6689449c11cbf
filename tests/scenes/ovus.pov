// reference: psnr 90 ssim 0.9999
// ovus (POV-Ray 3.7 "Ovus"): a bottom radius larger than the top one, the
// top larger than the bottom, and an ovus in a CSG difference; shadows on
// a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 1, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
ovus { 1, 0.6 pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 } translate <-3, 1, 0> }
ovus { 0.6, 1.1 pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.6 } rotate z * 30 translate <0, 0.7, 0.5> }
difference {
  ovus { 1, 0.7 }
  box { <-2, 0.3, -2>, <0, 2, 0> }
  pigment { color rgb <0.5, 0.6, 1> } finish { phong 0.4 } rotate y * -30 translate <3, 1, 0> }
