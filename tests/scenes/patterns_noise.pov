// reference: psnr 95 ssim 0.999
// Noise patterns with POV-Ray 3.7's noise (noise_generator 2): bozo,
// spotted, granite, marble, wood, agate; turbulence with octaves, omega,
// lambda; the turbulence warp on a non-noise pattern; noise_generator 1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { granite color_map { [0 rgb 0.9] [0.5 rgb <0.5, 0.45, 0.4>] [1 rgb 0.1] } scale 3 } }
sphere { 0, 1 pigment { bozo scale 0.3 } translate <-3.5, 1, 2.5> }
sphere { 0, 1 pigment { spotted color_map { [0 rgb <0.1, 0.1, 0.4>] [1 rgb <1, 0.9, 0.6>] } scale 0.2 noise_generator 1 }
  translate <-1.2, 1, 2.5> }
sphere { 0, 1 pigment { marble turbulence 0.8 octaves 4 omega 0.6 lambda 2.5 scale 0.7 } translate <1.2, 1, 2.5> }
sphere { 0, 1 pigment { wood turbulence <0.05, 0.05, 0> scale 0.15 rotate x*80 } translate <3.5, 1, 2.5> }
sphere { 0, 1 pigment { agate agate_turb 0.6 scale 0.5 } translate <-2.4, 1, -0.5> }
sphere { 0, 1 pigment { checker rgb <0.9, 0.2, 0.2>, rgb 1 turbulence 0.4 scale 0.35 } translate <0, 1, -0.5> }
sphere { 0, 1 pigment { marble color_map { [0 rgb 1] [0.8 rgb <0.2, 0.3, 0.5>] [1 rgb 0] } turbulence 1.5 } translate <2.4, 1, -0.5> }
