// reference: psnr 95 ssim 0.999
// mandel and julia patterns: iterations, exterior and interior types and
// factors (exterior 1, 2, 6; interior 0, 1), as pigments and as a normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
box { <-2.6, 0.05, 0>, <-0.1, 1.9, 0.1> pigment { mandel 60 color_map { [0 rgb 0] [0.2 rgb <0, 0.3, 1>] [1 rgb 1] } translate <0.6, 0, 0> } }
box { <0.1, 0.05, 0>, <2.6, 1.9, 0.1> pigment { julia <-0.75, 0.15>, 80 exterior 6, 0.3 interior 1, 1 color_map { [0 rgb <0.2, 0, 0>] [1 rgb <1, 1, 0.5>] } translate <-1.35, 0.9, 0> } }
box { <-2.6, -1.9, 0>, <-0.1, -0.05, 0.1> pigment { mandel 40 exterior 2, 0.5 interior 1, 2 color_map { [0 rgb <0, 0.3, 0>] [1 rgb <1, 0.8, 0.3>] } translate <0.6, -1, 0> } }
box { <0.1, -1.9, 0>, <2.6, -0.05, 0.1> pigment { rgb <0.9, 0.8, 0.6> } normal { julia <0.3, 0.5>, 40, 0.8 scale 0.8 translate <1.35, -1, 0> } }
