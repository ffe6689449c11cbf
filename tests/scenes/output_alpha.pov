// reference: psnr 90 ssim 0.9999 args +UA
// Output_Alpha (+UA): the background is a layer of its own opacity for
// camera rays and rays seen through glass, opaque in mirrors; the file
// stores colour apart from alpha (POV-Ray 3.7, trace.cpp ComputeSky).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.2, -6> look_at <0, 0.4, 0> angle 50 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgbft <0.9, 0.5, 0.2, 0.2, 0.3> }
sky_sphere { pigment { gradient y color_map { [0 rgbt <0.2, 0.3, 1, 0.6>] [1 rgbt <1, 1, 1, 1>] } } }
sphere { <-1.8, 0.7, 0>, 0.7 pigment { color rgbt <1, 0.2, 0.2, 0.5> } }
sphere { <0, 0.7, 0>, 0.7 pigment { color rgb 0.1 } finish { reflection 0.8 } }
sphere { <1.8, 0.7, 0>, 0.7 pigment { color rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.5 } }
box { <-3, -0.4, 1>, <3, 0, 3> pigment { checker color rgb 1 color rgbt <0.2, 0.8, 0.2, 0.7> } }
