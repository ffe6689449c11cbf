// reference: psnr 80 ssim 0.999
// Normal patterns with POV-Ray's formulas: bumps, dents, ripples, waves,
// wrinkles, quilted; a value pattern's slope (gradient with a slope_map,
// marble, granite with accuracy), bump_size, a normal_map, a declared
// normal scaled, no_bump_scale; lit, with highlights and a reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -11> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 12, -9> color rgb 1 }
light_source { <8, 6, -7> color rgb 0.4 }
background { color rgb <0.3, 0.4, 0.6> }
#declare Ripple = normal { ripples 0.6 frequency 3 }
plane { y, 0 pigment { rgb 0.7 } normal { Ripple scale 2 } finish { specular 0.4 } }
#declare F = finish { phong 0.8 phong_size 60 }
sphere { 0, 1 pigment { rgb <0.9, 0.3, 0.2> } normal { bumps 0.8 scale 0.2 } finish { F } translate <-3.6, 1, 2.5> }
sphere { 0, 1 pigment { rgb <0.3, 0.8, 0.3> } normal { dents 1.5 scale 0.3 } finish { F } translate <-1.2, 1, 2.5> }
sphere { 0, 1 pigment { rgb <0.3, 0.4, 0.9> } normal { waves 0.7 frequency 2 scale 0.5 } finish { F } translate <1.2, 1, 2.5> }
sphere { 0, 1 pigment { rgb <0.9, 0.8, 0.3> } normal { wrinkles bump_size 0.9 scale 0.3 } finish { F } translate <3.6, 1, 2.5> }
sphere { 0, 1 pigment { rgb 0.8 } normal { quilted 0.7 control0 0.3 control1 0.9 scale 0.3 } finish { F } translate <-3.6, 1, -0.5> }
sphere { 0, 1 pigment { rgb <0.8, 0.5, 0.9> }
  normal { gradient y, 1.2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.4 } finish { F } translate <-1.2, 1, -0.5> }
sphere { 0, 1 pigment { rgb <0.5, 0.9, 0.9> } normal { marble 0.8 turbulence 0.6 scale 0.5 } finish { F } translate <1.2, 1, -0.5> }
sphere { 0, 1 pigment { rgb 0.2 }
  normal { bozo normal_map { [0.4 bumps 1 scale 0.1] [0.6 granite 0.4 accuracy 0.01] } scale 0.5 }
  finish { reflection 0.5 } translate <3.6, 1, -0.5> }
box { <-1, 0, -1>, <1, 0.3, 1> pigment { rgb 0.9 } normal { bumps 0.5 scale <0.05, 1, 0.3> no_bump_scale } translate <0, 0, -3> }
