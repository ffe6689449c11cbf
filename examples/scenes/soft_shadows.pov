// Vermeer demonstration: soft shadows from area lights (POV-Ray 3.7's
// area_light, with jitter and adaptive subdivision).
// Render with:  vermeer render soft_shadows.pov -o soft_shadows.png +W640 +H480 +A0.3
// (POV-Ray renders it too: povray +Isoft_shadows.pov +W640 +H480 +A0.3)
// A large square light gives wide penumbrae that sharpen where an object
// touches the floor; a small round one beside it gives tighter shadows.
// `vermeer plan` shows the area-shadow effect; the statistics count the
// shadow rays to the lights' grid points as "area shadow".
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 }
background { color rgb <0.6, 0.7, 0.85> }

camera { location <0, 4, -8> look_at <0, 0.6, 0> angle 50 }

// A 3 x 3 unit square light, 9 x 9 points, jittered, refined adaptively.
light_source {
  <-3, 6, -2> color rgb 0.8
  area_light <3, 0, 0>, <0, 0, 3>, 9, 9
  adaptive 1
  jitter
}

// A small round light, warmer, from the right.
light_source {
  <5, 3, -1> color rgb <0.5, 0.4, 0.3>
  area_light <0.6, 0, 0>, <0, 0.6, 0>, 5, 5
  circular orient
  adaptive 1
  jitter
}

plane { y, 0 pigment { color rgb 0.85 } }

sphere { <-1.6, 0.8, 0>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.4 } }
box { <-0.5, 0, -0.5>, <0.5, 1.6, 0.5> rotate <0, 30, 0> translate <0.6, 0, 0.8> pigment { color rgb <0.3, 0.6, 0.9> } }
cylinder { <2.2, 0, -0.8>, <2.2, 0.25, -0.8>, 0.7 pigment { color rgb <0.9, 0.8, 0.3> } }
torus { 0.5, 0.15 rotate <70, 0, 0> translate <2.2, 0.95, -0.8> pigment { color rgb <0.3, 0.8, 0.4> } }
