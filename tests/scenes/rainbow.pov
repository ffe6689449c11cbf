// reference: psnr 63 ssim 0.999
// rainbow ("Rainbow"): two bands of filtering colours over a sky sphere
// and in front of objects (faint there: distance), an arc limited by
// arc_angle with a falloff towards its ends, a tilted up vector, a
// transmitting colour map entry.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 20, -100> angle 85 look_at <0, 20, 0> }
light_source { <100, 120, 40> color rgb 1 }
background { color rgb <0.5, 0.7, 0.9> }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.5, 0.7, 0.9>] [1 rgb <0.1, 0.1, 0.4>] } scale 2 translate -1 } }
#declare Bands = color_map {
  [0.000 rgb <1, 0.5, 1> filter 1]
  [0.100 rgb <1, 0.5, 1> filter 0.8]
  [0.300 rgb <0.2, 0.2, 1> filter 0.8]
  [0.500 rgb <0.2, 1, 0.2> filter 0.8]
  [0.700 rgb <1, 1, 0.2> filter 0.8]
  [0.900 rgb <1, 0.2, 0.2> filter 0.8 transmit 0.3] }
rainbow { angle 42.5 width 5 distance 1e3 direction <-0.2, -0.2, 1> color_map { Bands } }
// (A declared rainbow makes POV-Ray 3.7 fail as it exits, free(): invalid pointer.)
rainbow { angle 30 width 6 distance 1e7 direction <-0.2, -0.2, 1> color_map { Bands }
  up <0.3, 1, 0> arc_angle 150 falloff_angle 90 }
plane { y, -10 pigment { checker rgb <1, 1, 0> rgb <0, 0.6, 0> scale 20 } finish { ambient 0.2 diffuse 0.8 } }
sphere { <0, 25, 0>, 30 pigment { rgb <0.9, 0.2, 0.2> } finish { ambient 0.2 diffuse 0.6 phong 1 phong_size 20 } }
sphere { <-60, 10, 30>, 20 pigment { rgbf <0.9, 0.9, 1, 0.9> } interior { ior 1.3 } }
