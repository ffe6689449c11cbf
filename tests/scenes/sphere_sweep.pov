// reference: psnr 90 ssim 0.9999
// sphere_sweep (POV-Ray 3.7 "Sphere Sweep"): a linear sweep with growing
// and shrinking radii (a tube with bulges), a b_spline and a cubic_spline
// (Catmull-Rom) through the same spheres, and a sweep in a CSG
// difference; shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0> angle 55 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -0.5 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere_sweep { linear_spline 5, <-4, 0, 0>, 0.3, <-3, 1, 0>, 0.5, <-2, 0, 0.5>, 0.2, <-2.5, -0.2, 2>, 0.4, <-3.5, 1.5, 2>, 0.25
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 } }
sphere_sweep { b_spline 6, <-1, -0.5, 0>, 0.2, <-0.8, 0.5, -0.5>, 0.3, <0, 1.5, 0>, 0.45, <0.8, 0.5, 0.5>, 0.2,
  <1.2, 1.2, 1.5>, 0.35, <0.5, 2, 2>, 0.3
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.6 } translate <0, 0, -1.5> }
sphere_sweep { cubic_spline 6, <-1, -0.5, 0>, 0.2, <-0.8, 0.5, -0.5>, 0.3, <0, 1.5, 0>, 0.45, <0.8, 0.5, 0.5>, 0.2,
  <1.2, 1.2, 1.5>, 0.35, <0.5, 2, 2>, 0.3
  tolerance 1e-4
  pigment { color rgb <0.9, 0.5, 0.6> } finish { phong 0.6 } translate <0.3, 0, 2> }
difference {
  box { <2, -0.5, -1.5>, <4.5, 1.2, 1.5> }
  sphere_sweep { linear_spline 3, <2.5, 1.2, -2>, 0.4, <3.2, 0.6, 0>, 0.6, <4, 1.2, 2>, 0.3 }
  pigment { color rgb <0.5, 0.6, 1> } finish { phong 0.4 } }
