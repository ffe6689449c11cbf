// reference: psnr 95 ssim 0.999
// warp { turbulence | repeat | black_hole | cylindrical | spherical |
// toroidal | planar | cubic }, each between transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker rgb 1, rgb <0.2, 0.3, 0.5> warp { black_hole <0, 0, 1>, 2 strength 1.5 falloff 1.5 } warp { repeat x * 3 offset <0, 0, 0.5> flip z } scale 0.7 } }
sphere { 0, 1 pigment { bozo warp { turbulence 0.6 octaves 3 omega 0.6 lambda 2.5 } scale 0.3 } translate <-3.5, 1, 2.5> }
sphere { 0, 1 pigment { checker rgb <1, 0.5, 0>, rgb 0 scale 0.25 warp { spherical orientation y dist_exp 0 } scale <0.5, 0.25, 1> } translate <-1.2, 1, 2.5> }
sphere { 0, 1 pigment { gradient x color_map { [0 rgb 1] [0.5 rgb <0, 0.5, 0>] [1 rgb 1] } warp { cylindrical orientation y dist_exp 1 } scale 0.3 } translate <1.2, 1, 2.5> }
sphere { 0, 1 pigment { checker rgb 1, rgb <0.6, 0, 0> scale 0.1 warp { toroidal orientation y major_radius 0.8 dist_exp 0.5 } } translate <3.5, 1, 2.5> }
sphere { 0, 1 pigment { onion color_map { [0 rgb 1] [1 rgb <0, 0, 0.6>] } scale 0.4 warp { planar y, 0.3 } rotate z * 30 } translate <-2.4, 1, -0.5> }
sphere { 0, 1 pigment { checker rgb 1, rgb <0, 0.4, 0> scale 0.1 warp { cubic } } rotate <20, 30, 0> translate <0, 1, -0.5> }
sphere { 0, 1 pigment { marble turbulence 0.3 warp { black_hole <0.3, 0.3, -1>, 0.8 inverse } warp { repeat y * 0.8 flip x } scale 0.5 } translate <2.4, 1, -0.5> }
