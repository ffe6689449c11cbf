// reference: psnr 40 ssim 0.997
// bicubic_patch: a saddle-like patch (type 1, u_steps/v_steps, flatness)
// with a checker, and a bulging one (type 0), shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
bicubic_patch { type 1 flatness 0.1 u_steps 4 v_steps 4
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { checker color rgb <1, 0.2, 0.2> color rgb 1 scale 0.5 } finish { phong 0.6 }
  translate <-1.5, -1.5, 0> scale 0.6 rotate <60, -30, 0> translate <-1.6, 0.2, 0.5>
}
bicubic_patch { type 0
  <0, 0, 0>, <1, 0, 0>, <2, 0, 0>, <3, 0, 0>,
  <0, 1, 0>, <1, 1, 2>, <2, 1, 2>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 2>, <2, 2, 2>, <3, 2, 0>,
  <0, 3, 0>, <1, 3, 0>, <2, 3, 0>, <3, 3, 0>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.5 }
  translate <-1.5, -1.5, 0> scale 0.6 rotate <-90, 20, 0> translate <1.6, -0.9, 0.5>
}
