// reference: psnr 50 ssim 0.999
// A pre-3.7 scene: no assumed_gamma, so POV-Ray 3.7 keeps the old
// behaviour and colours are written as given.
#version 3.6;
camera { location <0, 1, -4> look_at <0, 0.8, 0> }
light_source { <3, 5, -4> color rgb 1 }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.8, 0.4, 0.1> } finish { phong 0.4 } }
plane { y, 0 pigment { color rgb <0.3, 0.5, 0.3> } }
