// Vermeer demonstration: motion blur, a Vermeer extension (POV-Ray 3.7 has
// none, and will not parse `motion` or `shutter`).
// Render with:  vermeer +Imotion_blur.pov +Omotion_blur.png +W640 +H480 --spp 36
// A ball rolls and bounces to the right, a top spins in place, a cube
// grows; the checkered floor and the pillar stand still and stay sharp.
// `vermeer plan motion_blur.pov` shows the motion blur effect and its causes.
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 }
background { color rgb <0.55, 0.7, 0.95> }

camera {
  location <0, 2.2, -7.5>
  look_at <0, 0.7, 0>
  angle 50
  shutter <0, 1>           // the exposure spans the whole motion (the default)
}

light_source { <-4, 9, -6> color rgb 1 }
light_source { <5, 4, -8> color rgb 0.35 shadowless }

plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.25 } finish { diffuse 0.8 } }

// The pillar: static, sharp.
cylinder { <0, 0, 2>, <0, 2.5, 2>, 0.25 pigment { color rgb <0.9, 0.85, 0.7> } }

// A ball rolling to the right: a rotation about its own centre and a
// translation, both growing over the shutter. The motion is written
// before the ball is placed, so it turns about its own centre.
sphere {
  0, 0.5
  pigment { radial frequency 8 color_map { [0.5 color Red] [0.5 color White] } rotate 90*x }
  finish { phong 0.6 }
  motion { rotate <0, 0, -70> translate <1.2, 0, 0> }
  translate <-2.5, 0.5, -1.2>
}

// A spinning top: two turns about its own axis (the motion sits before the
// translate, so it turns in place).
union {
  cone { <0, 0, 0>, 0, <0, 0.9, 0>, 0.55 }
  cylinder { <0, 0.9, 0>, <0, 1.1, 0>, 0.55 }
  box { <-0.5, 1.1, -0.1>, <0.5, 1.3, 0.1> pigment { color rgb <0.1, 0.3, 0.9> } }
  pigment { color rgb <1, 0.8, 0.1> }
  finish { phong 0.4 }
  motion { rotate <0, 720, 0> }
  translate <1.7, 0, -0.5>
}

// A cube that grows to twice its size about its base.
box {
  <-0.35, 0, -0.35>, <0.35, 0.7, 0.35>
  pigment { color rgb <0.2, 0.8, 0.4> }
  motion { scale 2 }
  translate <3.3, 0, 1.5>
}
