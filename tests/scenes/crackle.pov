// reference: psnr 72 ssim 0.999
// crackle (form, metric, offset, solid) and cells, as pigments and as a
// normal; POV-Ray's cell points, so the cells fall where POV-Ray's do.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { cells color_map { [0 rgb <0.2, 0.1, 0.1>] [1 rgb <0.9, 0.9, 0.7>] } scale 0.8 } }
sphere { 0, 1 pigment { crackle scale 0.4 } translate <-3.5, 1, 2.5> }
sphere { 0, 1 pigment { crackle form <1, 0, 0> color_map { [0 rgb 1] [0.6 rgb <0.2, 0.3, 0.6>] } scale 0.5 }
  translate <-1.2, 1, 2.5> }
sphere { 0, 1 pigment { crackle metric 1 color_map { [0 rgb <1, 0.3, 0>] [0.3 rgb 1] } scale 0.5 } translate <1.2, 1, 2.5> }
sphere { 0, 1 pigment { crackle solid color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } scale 0.4 }
  translate <3.5, 1, 2.5> }
sphere { 0, 1 pigment { crackle form <-1, 1, 1> offset 0.3 metric 3 scale 0.4 } translate <-2.4, 1, -0.5> }
sphere { 0, 1 pigment { rgb <0.8, 0.7, 0.5> } normal { crackle 0.8 scale 0.3 } translate <0, 1, -0.5> }
sphere { 0, 1 pigment { crackle turbulence 0.3 color_map { [0 rgb 0] [0.1 rgb <0.9, 0.8, 0.2>] } scale <0.5, 0.3, 0.5> }
  translate <2.4, 1, -0.5> }
