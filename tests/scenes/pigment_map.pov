// reference: psnr 95 ssim 0.999
// pigment_map (entries read at the map pattern's warped point), the
// pigment list form, and average over pigment, texture and normal maps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
#declare Stripes = pigment { gradient x color_map { [0 rgb 1] [0.5 rgb 1] [0.5 rgb <0.6, 0, 0>] [1 rgb <0.6, 0, 0>] } scale 0.2 }
plane { y, 0 pigment { checker pigment { Stripes } pigment { bozo scale 0.3 } scale 2 } }
sphere { 0, 1 pigment { gradient y pigment_map { [0 Stripes] [0.5 Stripes rotate z * 90] [1 rgb <0, 0.4, 0>] }
  turbulence 0.3 scale 2 translate -y } translate <-3.5, 1, 2.5> }
sphere { 0, 1 pigment { average pigment_map { [1 Stripes] [2 Stripes rotate y * 90] [1 crackle scale 0.3] } }
  translate <-1.2, 1, 2.5> }
sphere { 0, 1 texture { average texture_map { [1 pigment { rgb <1, 0, 0> } finish { phong 1 }]
  [1 pigment { Stripes } finish { reflection 0.3 }] } } translate <1.2, 1, 2.5> }
sphere { 0, 1 pigment { rgb <0.8, 0.7, 0.5> } normal { average normal_map { [1 bumps 0.8 scale 0.2] [1 gradient x 0.6 scale 0.3] } }
  translate <3.5, 1, 2.5> }
sphere { 0, 1 pigment { radial frequency 6 pigment_map { [0.3 rgbf <1, 1, 1, 0.8>] [0.3 Stripes] } rotate x * 90 }
  translate <0, 1, -0.5> }
