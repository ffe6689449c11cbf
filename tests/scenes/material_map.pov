// reference: psnr 86 ssim 0.999
// material_map ("Material Maps"): a palette PNG's indices pick textures
// (povmap.png, four textures, one with a normal, one reflecting), once
// (texture 0 outside the image), an RGB PNG's red times 255 (numbers past
// the list wrap modulo its length), map_type 1 on a sphere, transforms
// after the map, and the map in a declared texture seen through a shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 1, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.4 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0
  texture { material_map { png "povmap.png" once
      texture { pigment { rgb <0.3, 0.1, 1> } normal { ripples 0.8 frequency 10 } finish { specular 0.7 } scale 0.2 }
      texture { pigment { rgb 1 } finish { ambient 0 diffuse 0.2 reflection 0.7 } }
      texture { pigment { rgb <1, 0.4, 0.7> } }
      texture { pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } scale 0.3 } }
    rotate x * 90 scale <8, 1, 5> translate <-4, 0, -2> } }
#declare Numbers = texture { material_map { png "images/numbers.png"
    texture { pigment { rgb <0.9, 0.9, 0.2> } }
    texture { pigment { rgbf <0.2, 0.9, 0.3, 0.6> } }
    texture { pigment { rgb <0.8, 0.2, 0.2> } finish { phong 0.8 } } } }
sphere { 0, 1 texture { Numbers } translate <-2.2, 1, 0.5> }
sphere { 0, 1 texture { material_map { png "povmap.png" map_type 1
      texture { pigment { rgb <0.2, 0.3, 0.9> } }
      texture { pigment { rgb <1, 0.9, 0.7> } finish { phong 1 } }
      texture { pigment { rgb <0.1, 0.6, 0.2> } } } rotate y * 40 }
  translate <1.5, 1, 0.5> }
box { <-1, 0, -1>, <1, 0.1, 1> texture { Numbers scale 0.25 } rotate x * -60 translate <3.2, 2.2, -2> }
