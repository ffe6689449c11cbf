// reference: psnr 90 ssim 0.9999
// prism with conic_sweep: linear and cubic curves scaled by the height
// (cones from the origin), a truncated one (height1 above 0) and one cut by
// a sphere in a difference; shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.2, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
prism { conic_sweep linear_spline 0, 1, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.5 } rotate <180, 20, 0> translate <-2.3, 0, 0.5> }
prism { conic_sweep cubic_spline 0.3, 1, 8,
  <0, 0.8>, <1, 0>, <0.3, -0.6>, <-1, -0.2>, <-0.4, 0.9>, <1, 0>, <0.3, -0.6>, <-1, -0.2>
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 } scale <1.3, 1.8, 1.3> translate <0, -1.5, 1> }
difference {
  prism { conic_sweep linear_spline 0.2, 1, 4, <-1, -1>, <1, -1>, <0, 1>, <-1, -1> }
  sphere { <0, 1, 0>, 0.5 }
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.5 } scale 1.5 rotate <0, -30, 0> translate <2.2, -1.3, -0.8>
}
