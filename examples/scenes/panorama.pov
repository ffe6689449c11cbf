// Vermeer demonstration: a 360 x 120 degree panorama with POV-Ray's
// spherical camera and its two angles.
// Render with:  vermeer +Ipanorama.pov +Opanorama.png +W960 +H320
// Try `cylinder 1` with `angle 360` instead of `spherical ... angle 360, 120`.
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 }
background { color rgb <0.45, 0.6, 0.9> }

camera { spherical location <0, 1.4, 0> look_at <0, 1.4, 1> angle 360, 120 }

light_source { <-5, 10, -6> color White }

#declare I = 0;
#while (I < 12)
  #declare H = 0.6 + 0.5 * mod(I, 3);
  box {
    <-0.4, 0, -0.4>, <0.4, H, 0.4>
    translate <4, 0, 0> rotate <0, I * 30, 0>
    pigment { color rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(I), I / 12> }
  }
  sphere { <4, H + 0.3, 0>, 0.3 rotate <0, I * 30, 0> pigment { color White } finish { phong 0.8 } }
  #declare I = I + 1;
#end

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.35 } }
