// reference: psnr 48 ssim 0.999
// TrueType text: timrom.ttf and cyrvetic.ttf (POV-Ray's own fonts),
// kerning pairs (AV, Wo, To), holes (e, o, B, 8), thickness and the
// per-character offset, sides seen at an angle, text in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.6, 1.5, -5.4> look_at <1.6, 0.3, 0> angle 54 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -0.6 pigment { checker color rgb 0.9 color rgb 0.5 } }
text { ttf "timrom.ttf" "AVTo eB8" 0.25, 0
  pigment { color rgb <1, 0.7, 0.2> } finish { phong 0.6 }
  translate <-0.2, 0.9, 0.5>
}
text { ttf "cyrvetic.ttf", "Wo!%", 0.6, <0.08, 0.05, 0>
  pigment { color rgb <0.3, 0.9, 0.4> }
  rotate <0, -35, 0> translate <-0.3, -0.55, -0.6>
}
difference {
  box { <0, -0.2, 0>, <1.6, 0.9, 0.3> }
  text { ttf "timrom.ttf" "Hi" 0.5, 0 translate <0.25, 0, -0.1> }
  pigment { color rgb <0.8, 0.3, 0.3> }
  rotate <0, 25, 0> translate <2.2, -0.55, -0.5>
}
