// Vermeer demonstration: glossy reflection and refraction, a Vermeer
// extension (POV-Ray 3.7 takes neither `blur` nor `samples` here).
// Render with:  vermeer render glossy.pov -o glossy.png +W640 +H480 --spp 4
// Left to right: a mirror ball (blur 0, POV-Ray's reflection), satin
// (blur 0.08), a broad sheen (blur 0.25), and frosted glass (interior
// blur 0.06); the floor is brushed metal (blur 0.04).
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 max_trace_level 8 }
background { color rgb <0.55, 0.7, 0.95> }

camera { location <0, 2.2, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <6, 5, -3> color rgb 0.4 }

plane {
  y, 0
  pigment { checker color rgb 0.35, color rgb 0.15 }
  finish { diffuse 0.5 reflection { 0.45 blur 0.04 samples 8 } }
}

// A striped wall behind, so the blur has edges to spread.
box {
  <-8, 0, 4>, <8, 5, 4.2>
  pigment { gradient x color_map { [0.5 color rgb <0.9, 0.2, 0.1>] [0.5 color rgb 0.95] } scale 0.8 }
}

#declare Ball = sphere { <0, 0.75, 0>, 0.75 }

object { Ball translate -3.0*x pigment { color rgb 0.1 } finish { ambient 0 diffuse 0.1 reflection { 0.9 } } }
object { Ball translate -1.0*x pigment { color rgb 0.1 } finish { ambient 0 diffuse 0.1 reflection { 0.9 blur 0.08 } } }
object { Ball translate 1.0*x pigment { color rgb <0.8, 0.6, 0.2> } finish { ambient 0 diffuse 0.2 reflection { 0.8 blur 0.25 samples 16 } } }
object {
  Ball translate 3.0*x
  pigment { color rgbf <0.95, 1, 0.95, 0.92> }
  finish { ambient 0 diffuse 0.05 }
  interior { ior 1.5 blur 0.06 samples 8 }
}
