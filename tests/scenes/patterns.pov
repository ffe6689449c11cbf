// reference: psnr 95 ssim 0.999
// Pigment patterns (POV-Ray 3.7 "Patterns"): checker (list form and
// default map), gradient with a colour map, hexagon, brick with mortar,
// radial, onion, spherical, cylindrical, planar, boxed, leopard, quilted;
// a declared colour map; pigment transforms and object transforms after the
// texture; wave types, frequency and phase; a transmitting colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -11> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.8>, color rgb <0.2, 0.3, 0.2> scale 1.5 rotate y*20 } }
// Back row
sphere { 0, 1 pigment { gradient y color_map { [0 rgb <1, 0, 0>] [0.5 rgb <1, 1, 0>] [1 rgb <0, 0, 1>] } scale 0.5 }
  translate <-4.5, 1, 3> }
sphere { 0, 1 pigment { hexagon rgb <1, 0.8, 0.2>, rgb <0.2, 0.6, 1>, rgb 1 scale 0.25 rotate x*90 } translate <-1.5, 1, 3> }
box { -1, 1 pigment { brick rgb 0.7, rgb <0.7, 0.2, 0.1> brick_size <0.5, 0.2, 0.25> mortar 0.04 } translate <1.5, 1, 3> }
sphere { 0, 1 pigment { radial frequency 6 rotate x*90 } translate <4.5, 1, 3> }
// Front row
#declare Onion_Map = color_map { [0 rgb <0.1, 0.5, 0.1>] [1 rgb <0.9, 1, 0.6>] }
sphere { 0, 1 pigment { onion color_map { Onion_Map } scale 0.3 } translate <-4.5, 1, -0.5> }
sphere { 0, 1 pigment { spherical color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } scale 1.2 } translate <-2.7, 1, -0.5> }
sphere { 0, 1 pigment { cylindrical sine_wave color_map { [0 rgb <0, 0, 0.5>] [1 rgb <0.8, 0.9, 1>] } } translate <-0.9, 1, -0.5> }
sphere { 0, 1 pigment { planar triangle_wave frequency 3 phase 0.2 } translate <0.9, 1, -0.5> }
sphere { 0, 1 pigment { boxed cubic_wave color_map { [0 rgb <0.2, 0, 0.3>] [0.6 rgb <1, 0.3, 0.5>] [1 rgb 1] } scale 0.9 }
  translate <2.7, 1, -0.5> }
sphere { 0, 1 pigment { leopard scale 0.15 color_map { [0 rgb <1, 0.8, 0.4>] [0.3 rgb <0.3, 0.2, 0>] } } translate <4.5, 1, -0.5> }
// A texture moved by the object transforms written after it.
box { -0.6, 0.6 texture { pigment { checker scale 0.3 } } rotate <30, 40, 0> translate <-2.5, 0.6, -3.5> }
sphere { 0, 0.7 pigment { quilted control0 0.5 control1 0.8 scallop_wave scale 0.25 } translate <0, 0.7, -3.5> }
sphere { 0, 0.7 pigment { gradient x poly_wave 2 scale 0.4 } scale <1.5, 1, 1> translate <2.5, 0.7, -3.5> }
// A colour map with transmit: refraction and filtered shadows see the pattern.
sphere { 0, 0.6 pigment { checker rgbt <1, 1, 1, 0.8>, rgb <0.2, 0.2, 0.8> scale 0.3 } interior { ior 1.0 }
  translate <4.6, 0.6, -3.3> }
