// reference: psnr 60 ssim 0.999
// height_field (POV-Ray 3.7 "Height Field"): a palette PNG (its indices
// are the heights) smooth, the same with a water level, a 16-bit grey
// saddle, an 8-bit colour image (red the high byte, green the low) and a
// height field clipped by a cylinder; shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -8> look_at <0, 0, 0> angle 55 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 5, -5> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -0.01 pigment { checker color rgb 0.9 color rgb 0.5 } }
height_field { png "plasma3.png" smooth
  pigment { color rgb <1, 0.7, 0.4> } finish { phong 0.4 }
  translate <-0.5, 0, -0.5> scale <3, 1, 3> translate <-2.2, 0, 1.2> }
height_field { png "plasma3.png" water_level 0.4
  pigment { color rgb <0.4, 0.9, 0.5> }
  translate <-0.5, 0, -0.5> scale <3, 1, 3> rotate y * 30 translate <2.2, 0, 1.2> }
height_field { png "images/saddle16.png"
  pigment { color rgb <0.9, 0.5, 0.6> } finish { phong 0.6 }
  translate <-0.5, 0, -0.5> scale <2.2, 1.2, 2.2> translate <-2, 0, -2> }
height_field { "images/bytes.png" smooth
  pigment { color rgb <0.5, 0.6, 1> } finish { phong 0.6 }
  translate <-0.5, 0, -0.5> scale <2.2, 1, 2.2> rotate -y * 20 translate <2, 0, -2> }
height_field { png "plasma3.png"
  translate <-0.5, 0, -0.5> scale <3, 1.5, 3>
  clipped_by { cylinder { -2 * y, 2 * y, 0.9 } }
  pigment { color rgb <0.9, 0.9, 0.3> } finish { phong 0.5 }
  translate <0, 0, -0.2> }
