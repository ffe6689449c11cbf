// reference: psnr 90 ssim 0.999
// Iridescence with turbulence: the film's thickness varies with the
// scene's noise at the point (irid { ... turbulence T }), on a sphere, in
// its reflection, on a transformed object, and with noise_generator 1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, 6> color rgb <0.4, 0.4, 0.5> }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { color rgb <0.7, 0.6, 0.5> } finish { reflection 0.3 irid { 0.3 thickness 0.8 turbulence 0.5 } } }
sphere { <-2.5, 1, 0>, 1 pigment { color rgb <0.3, 0.4, 0.9> }
  finish { diffuse 0.6 phong 0.5 irid { 0.5 thickness 0.5 turbulence 0.75 } } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.9, 0.9> }
  finish { diffuse 0.4 reflection 0.4 irid { 0.6 thickness 2 turbulence <0.5, 0, 0> } } scale <1, 1.2, 1> rotate 30*y }
sphere { <2.5, 1, 0>, 1 pigment { color rgb <0.8, 0.3, 0.3> }
  finish { diffuse 0.7 irid { 0.4 thickness 8 turbulence 0.3 } } }
