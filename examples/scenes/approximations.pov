// Vermeer demonstration: approximations as accuracy settings.
// A glass ball whose reflection follows Fresnel's law, a chrome ball and a
// fine checker floor that aliases on a regular sample grid.
// Measure them with (docs/accuracy.md):
//   vermeer sweep approximations.pov --vary fresnel=schlick,exact \
//     --vary grid=1,4,9,16,25 --vary spp=1,4,9,16,25 --vary depth=1,2,3,5,8 +W160 +H120
// POV-Ray renders it too: povray +Iapproximations.pov +W320 +H240 +A0.3
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
background { color rgb <0.55, 0.65, 0.8> }

camera { location <0, 1.6, -5> look_at <0, 0.7, 0> angle 48 }
light_source { <4, 7, -5> color rgb 1 }

// A floor of fine checks: the regular grid's moire, the jittered grid's noise.
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.15 scale 0.18 } }

// Glass: its reflection rises from 4 % facing to all at grazing.
sphere { <-0.9, 1, 0>, 1
  pigment { color rgbf <0.98, 0.98, 1.0, 0.96> }
  finish { reflection { 0, 1 fresnel } specular 0.8 roughness 0.002 conserve_energy }
  interior { ior 1.5 }
}
// Chrome, facing the glass: light goes back and forth (the depth sweep).
sphere { <1.3, 0.7, 0.4>, 0.7
  pigment { color rgb 0.1 }
  finish { ambient 0 diffuse 0.1 reflection 0.9 phong 0.8 phong_size 80 }
}
