// reference: psnr 95 ssim 0.999
// magnet patterns (magnet 1 and 2, mandel and julia forms) and mandel and
// julia with exponent 3, 4 and 6 (the binomial form), as pigments and as
// a normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at <0, 0, 0> angle 55 }
light_source { <-5, 8, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
#declare M = color_map { [0 rgb 0] [0.3 rgb <0, 0.3, 1>] [0.7 rgb <1, 0.6, 0>] [1 rgb 1] }
box { <-3.3, 0.05, 0>, <-1.15, 1.9, 0.1> pigment { magnet 1 mandel 40 color_map { M } scale 0.6 translate <-2, 1, 0> } }
box { <-1.05, 0.05, 0>, <1.05, 1.9, 0.1> pigment { magnet 2 mandel 60 exterior 1, 1 color_map { M } scale 0.5 translate <0, 1, 0> } }
box { <1.15, 0.05, 0>, <3.3, 1.9, 0.1> pigment { magnet 1 julia <0.6, 0.2>, 50 interior 1, 1 color_map { M } scale 0.7 translate <2.2, 1, 0> } }
box { <-3.3, -1.9, 0>, <-1.15, -0.05, 0.1> pigment { mandel 40 exponent 3 color_map { M } translate <-2.2, -1, 0> } }
box { <-1.05, -1.9, 0>, <1.05, -0.05, 0.1> pigment { julia <-0.4, 0.6>, 60 exponent 4 exterior 6, 0.3 color_map { M } translate <0, -1, 0> } }
box { <1.15, -1.9, 0>, <3.3, -0.05, 0.1> pigment { mandel 30 exponent 6 color_map { M } translate <2.2, -1, 0> } }
box { <-3.3, -2.6, -0.5>, <3.3, -2.0, 0.1> pigment { rgb <0.9, 0.8, 0.6> } normal { magnet 2 julia <0.3, 0.1>, 30, 0.6 scale 0.4 } }
