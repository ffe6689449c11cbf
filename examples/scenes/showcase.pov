// Vermeer showcase: what the walking skeleton renders.
// Render with:  vermeer +Ishowcase.pov +Oshowcase.png +W640 +H480 +A0.3
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 max_trace_level 8 }
background { color rgb <0.55, 0.7, 0.95> }

camera {
  location <0, 3.2, -9>
  look_at <0, 1, 0>
  angle 48
}

light_source { <-6, 12, -8> color rgb <1, 0.95, 0.9> }
light_source { <8, 6, -3> color rgb <0.25, 0.3, 0.4> shadowless }

#declare Mirror = finish { ambient 0.02 diffuse 0.15 reflection 0.85 phong 1 phong_size 120 };
#declare Glossy = finish { diffuse 0.7 phong 0.6 phong_size 60 reflection 0.08 };

// A ring of small coloured spheres around a mirror ball.
#declare Ring = 0;
#while (Ring < 8)
  #declare A = Ring * 45;
  sphere {
    <0, 0.45, 0>, 0.45
    translate <2.6, 0, 0>
    rotate <0, A, 0>
    pigment { color rgb <0.5 + 0.5 * sin(radians(A)), 0.5 + 0.5 * cos(radians(A)), 0.6> }
    finish { Glossy }
  }
  #declare Ring = Ring + 1;
#end

sphere { <0, 1.3, 0>, 1.3 pigment { color rgb 0.9 } finish { Mirror } }

box {
  <-0.6, 0, -0.6>, <0.6, 1.2, 0.6>
  rotate <0, 30, 0>
  translate <-3.8, 0, 2.5>
  pigment { color rgb <0.85, 0.3, 0.2> }
  finish { Glossy }
}
box {
  <-0.5, 0, -0.5>, <0.5, 2.4, 0.5>
  rotate <0, -20, 0>
  translate <3.9, 0, 3>
  pigment { color rgb <0.2, 0.5, 0.85> }
  finish { Glossy }
}

plane {
  y, 0
  pigment { color rgb <0.75, 0.72, 0.65> }
  finish { diffuse 0.8 reflection 0.15 }
}
