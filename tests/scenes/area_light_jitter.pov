// reference: psnr 48 ssim 0.99
// area_light with jitter: POV-Ray draws random offsets, vermeer a hash of
// the shading point and cell (deterministic); the images agree up to that noise.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -10> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -4> color rgb 0.7 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 1 jitter }
light_source { <6, 8, -2> color rgb 0.4 area_light <2, 0, 0>, <0, 2, 0>, 4, 4 adaptive 0 circular orient }
light_source { <0, 12, 4> color rgb 0.5 spotlight point_at <0, 0, 0> radius 25 falloff 35
  area_light <1.5, 0, 0>, <0, 0, 1.5>, 3, 3 adaptive 2 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.5, 0, -1>, <2.5, 2, 1> pigment { rgb <0.3, 0.5, 0.9> } rotate y*20 }
cylinder { <0, 0, 2.5>, <0, 3, 2.5>, 0.3 pigment { rgb <0.3, 0.8, 0.3> } }
sphere { <3, 0.6, -2.5>, 0.6 pigment { rgbf <1, 1, 1, 0.8> } interior { ior 1.3 } }
