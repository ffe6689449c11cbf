// reference: psnr 90 ssim 0.9999
// Light sources inside CSG and placed with `object { Light }` move with
// the transforms that follow them (POV-Ray 3.7, "Light Sources").
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Lamp = union {
  light_source { <0, 2.5, -1> color rgb <1, 0.8, 0.6> }
  sphere { 0, 0.5 pigment { color Red } }
  box { <-0.2, 0, 1>, <0.2, 1.5, 1.4> pigment { color Yellow } }
};
object { Lamp translate <-2.5, 0.5, 0> }
object { Lamp rotate 40*y translate <2.5, 0.5, 1> }
#declare Fill = light_source { <0, 0, 0> color rgb <0.3, 0.4, 0.6> }
object { Fill translate <0, 8, -4> }
cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.4 pigment { color White } }
