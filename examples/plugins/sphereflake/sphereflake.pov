// The sphere flake, rendered with the out-of-tree plugin:
//   VERMEER_PLUGIN_PATH=<plugin build folder> vermeer +Isphereflake.pov +W640 +H480 +A0.3
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <3.3, 3.6, -5.2> look_at <0, 0.2, 0> angle 45 }
light_source { <-4, 8, -6> color White }
light_source { <6, 3, -2> color rgb 0.3 shadowless }
sphereflake {
  <0, 0, 0>, 1
  depth 5
  pigment { color rgb <0.85, 0.8, 0.7> }
  finish { diffuse 0.4 reflection 0.5 phong 0.8 phong_size 80 }
}
plane { y, -1 pigment { color rgb <0.3, 0.35, 0.45> } finish { reflection 0.1 } }
background { color rgb <0.6, 0.7, 0.9> }
