// reference: psnr 95 ssim 0.999
// bump_map ("Bump Map"): an indexed PNG's colours as heights (interpolate 2,
// once, bump_size), its palette indices (use_index, map_type 1), uv_mapping
// of a bump_map and of a normal pattern, and the normal list form
// (`checker normal { } normal { }`).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.4 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { rgb 0.8 } finish { phong 0.6 }
  normal { bump_map { png "bumpmap_.png" bump_size 4 interpolate 2 once } rotate x * 90 scale 6 translate <-3, 0, -2> } }
sphere { 0, 1 pigment { rgb <1, 0.7, 0.4> } finish { phong 1 }
  normal { bump_map { png "test.png" map_type 1 use_index bump_size 0.3 } } translate <-2.4, 1, 0> }
sphere { 0, 1 pigment { rgb <0.5, 0.8, 1> } finish { phong 1 }
  normal { uv_mapping bump_map { png "bumpmap_.png" bump_size 6 } } translate <0, 1, 0> }
box { -1, 1 texture { uv_mapping pigment { rgb <0.9, 0.9, 0.6> } normal { bumps 0.8 scale 0.05 } finish { phong 0.8 } }
  rotate <20, 30, 0> scale 0.8 translate <2.4, 1, 0> }
box { <-1, 0, -1>, <1, 0.3, 1> pigment { rgb 0.9 } finish { phong 0.5 }
  normal { checker normal { gradient x, 0.8 sine_wave scale 0.2 } normal { bumps 1 scale 0.1 } scale 0.5 }
  translate <0, 0, -2.5> }
