// reference: psnr 78 ssim 0.999
// A texture_map's turbulence and warps move the point its entries are read
// at (trace.cpp's ComputeOneTextureColour hands its warped point down):
// entries with patterns of their own, under classic turbulence, a warp
// block and a black hole; the entries' normals follow; an average
// texture_map with turbulence; a shadow through a warped map; image_map and
// material_map `repeat` and `offset` (with once: the first copy only).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.4 }
background { color rgb <0.3, 0.4, 0.6> }
#declare Stripes = texture { pigment { gradient x color_map { [0 rgb <0.9, 0.2, 0.1>] [0.5 rgb 1] [1 rgb <0.9, 0.2, 0.1>] } scale 0.4 } }
#declare Dots = texture { pigment { bozo color_map { [0 rgb <0.1, 0.3, 0.9>] [1 rgb <0.9, 0.9, 0.3>] } scale 0.3 }
  normal { bumps 0.6 scale 0.2 } finish { phong 0.6 } }
plane { y, 0
  texture { checker texture { Stripes scale 2 } texture { Dots scale 2 } turbulence 0.4 octaves 4 scale 2 } }
sphere { 0, 1
  texture { gradient y texture_map { [0.3 Stripes] [0.7 Dots] } warp { turbulence <0.5, 0.8, 0.2> lambda 2.5 }
    scale 0.8 }
  translate <-2.5, 1, 0> }
sphere { 0, 1
  texture { radial frequency 4 texture_map { [0.5 Stripes] [0.5 Dots] }
    warp { black_hole <0.3, 0, 0>, 1 strength 1.5 falloff 2 } rotate x * 90 }
  translate <0, 1, 1> }
sphere { 0, 1
  texture { average texture_map { [1 Stripes] [2 Dots] } turbulence 0.8 }
  translate <2.5, 1, 0> }
// A thin floating slab whose map mixes clear and coloured entries casts a
// warped shadow.
box { <-1, 0, -1>, <1, 0.05, 1>
  texture { gradient x texture_map { [0.5 pigment { rgbt <1, 1, 1, 0.9> }] [0.5 pigment { rgb <0.2, 0.6, 0.2> } finish { phong 1 } scale 0.2] }
    turbulence 0.5 scale 0.5 }
  translate <2.7, 2.7, -2.5> }
box { <-1, -1, -1>, <1, 1, 1>
  pigment { image_map { png "povmap.png" repeat <2, 3> offset <0.25, 0.1> } translate <-0.5, -0.5, 0> scale 2 }
  scale <0.8, 0.8, 0.05> rotate y * 20 translate <-3.2, 3.3, 3> }
box { <-1, -1, -1>, <1, 1, 1>
  texture { material_map { png "povmap.png" once repeat <2, 2> offset <0.3, 0>
      texture { pigment { rgb <0.3, 0.1, 1> } }
      texture { pigment { rgb 1 } finish { phong 0.8 } }
      texture { pigment { rgb <1, 0.4, 0.7> } }
      texture { pigment { rgb <0.1, 0.7, 0.3> } } }
    translate <-0.5, -0.5, 0> scale 2 }
  scale <0.8, 0.8, 0.05> rotate y * -20 translate <3.2, 3.3, 3> }
