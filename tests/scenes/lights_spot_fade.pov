// reference: psnr 60 ssim 0.999
// Lights: spotlight (point_at, radius, falloff, tightness), parallel
// light, fade_distance/fade_power on point and spot lights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.5, 0> }
light_source { <-3, 6, -2> color rgb <1, 0.9, 0.7> spotlight point_at <-2, 0, 1> radius 12 falloff 25 tightness 5 }
light_source { <4, 5, -1> color rgb <0.5, 0.7, 1> spotlight point_at <3, 0, 2> radius 20 falloff 22 fade_distance 4 fade_power 2 }
light_source { <0, 3, -3> color rgb 0.4 fade_distance 2 fade_power 1 }
light_source { <0, 50, -50> color rgb 0.25 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-2, 1, 1>, 1 pigment { color rgb <0.9, 0.4, 0.3> } finish { phong 0.6 } }
box { <2, 0, 1>, <4, 2, 3> rotate y*20 pigment { color rgb <0.4, 0.8, 0.4> } }
sphere { <0.5, 0.6, -1>, 0.6 pigment { color rgb <0.4, 0.5, 0.9> } finish { specular 0.5 } }
