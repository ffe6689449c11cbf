// reference: psnr 95 ssim 0.999
// spiral1 and spiral2 (arms, the default triangle wave, other waves,
// turbulence), as pigments and as a normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { spiral1 5 color_map { [0 rgb 1] [1 rgb <0.3, 0.2, 0.1>] } rotate x * 90 scale 2 } }
sphere { 0, 1 pigment { spiral1 3 } translate <-3.5, 1, 2.5> }
sphere { 0, 1 pigment { spiral2 8 color_map { [0.5 rgb <0.2, 0, 0>] [0.5 rgb 1] } scale 0.8 } translate <-1.2, 1, 2.5> }
sphere { 0, 1 pigment { spiral1 2 sine_wave frequency 2 color_map { [0 rgb <0, 0.4, 0>] [1 rgb 1] } scale 0.5 } rotate y * 30 translate <1.2, 1, 2.5> }
sphere { 0, 1 pigment { spiral2 -4 turbulence 0.3 color_map { [0 rgb <0, 0, 0.6>] [1 rgb 1] } scale 0.6 } translate <3.5, 1, 2.5> }
sphere { 0, 1 pigment { rgb <0.8, 0.7, 0.5> } normal { spiral1 6, 0.6 scale 0.4 } translate <-1.2, 1, -0.5> }
sphere { 0, 1 pigment { spiral1 4 ramp_wave phase 0.3 scale 0.4 } rotate x * -60 translate <1.2, 1, -0.5> }
