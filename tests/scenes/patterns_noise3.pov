// reference: psnr 51 ssim 0.999
// noise_generator 3 (POV-Ray's Perlin-style solid noise): the scene's
// generator for bozo, granite, marble (turbulence), wrinkles and a bumps
// normal; a pattern's own generator 2 under it (agate), and an isosurface
// over f_noise_generator(x, y, z, 3).
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 noise_generator 3 }
camera { location <0, 0, -7> look_at <0, 0, 0> angle 60 }
light_source { <-5, 10, -10> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare Map = color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.9, 0.8, 0.4>] [1 rgb <1, 1, 1>] }
sphere { <-2.4, 1.2, 0>, 1 pigment { bozo color_map { Map } scale 0.3 } }
sphere { <0, 1.2, 0>, 1 pigment { granite color_map { Map } scale 2 } }
sphere { <2.4, 1.2, 0>, 1 pigment { marble turbulence 0.8 color_map { Map } scale 0.7 } }
sphere { <-2.4, -1.2, 0>, 1 pigment { wrinkles color_map { Map } scale 0.4 } }
sphere { <0, -1.2, 0>, 1 pigment { color rgb <0.8, 0.6, 0.4> } normal { bumps 0.8 scale 0.2 } }
sphere { <2.4, -1.2, 0>, 1 pigment { agate noise_generator 2 color_map { Map } scale 0.8 } }
isosurface { function { y + 2.2 - 0.6 * f_noise_generator(x * 2, 0, z * 2, 3) }
  contained_by { box { <-4, -2.6, -1>, <4, -1.4, 3> } } max_gradient 3
  pigment { color rgb <0.3, 0.8, 0.4> } }
