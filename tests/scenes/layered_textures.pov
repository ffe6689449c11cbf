// reference: psnr 95 ssim 0.999
// Layered textures (a transmitting layer over another, three deep, one
// with its own normal), texture_map with pigment and finish bodies,
// checker and hexagon lists of textures, material { texture interior },
// a declared material, a pigment added to a layered object's top layer, a declared layered texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -11> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 12, -9> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0
  texture { checker texture { pigment { rgb 0.8 } } texture { pigment { rgb <0.4, 0.3, 0.2> } finish { reflection 0.3 } } }
}
sphere { 0, 1 texture { pigment { rgb <0.2, 0.3, 0.9> } }
  texture { pigment { gradient y color_map { [0.5 rgbt <1, 1, 1, 1>] [0.5 rgb <1, 0.9, 0.2>] } scale 0.3 } finish { phong 0.6 } }
  translate <-3.6, 1, 2.5> }
sphere { 0, 1 texture { pigment { rgb <0.8, 0.2, 0.2> } finish { specular 0.5 } }
  texture { pigment { bozo color_map { [0.4 rgbf <0.2, 1, 0.2, 0.8>] [0.7 rgbt <1, 1, 1, 1>] } scale 0.3 } normal { bumps 0.5 scale 0.1 } }
  texture { pigment { radial frequency 8 color_map { [0.8 rgbt 1] [0.8 rgb 0.1] } } }
  translate <-1.2, 1, 2.5> }
sphere { 0, 1
  texture { gradient x texture_map { [0.3 pigment { rgb <1, 0.5, 0> } finish { phong 1 }] [0.7 pigment { rgb <0, 0.4, 1> } finish { reflection 0.4 }] }
            scale 0.8 translate -0.4*x }
  translate <1.2, 1, 2.5> }
sphere { 0, 1 texture { hexagon texture { pigment { rgb 1 } } texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 0, 0.6> } } scale 0.25 rotate x*90 }
  translate <3.6, 1, 2.5> }
#declare Glass = material { texture { pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { reflection 0.1 phong 0.8 } } interior { ior 1.5 } }
sphere { 0, 1 material { Glass } translate <-2.4, 1, -0.5> }
sphere { 0, 1 material { texture { pigment { rgb <0.9, 0.9, 0.3> } normal { dents 2 scale 0.2 } } scale 1 } translate <0, 1, -0.5> }
sphere { 0, 1 texture { pigment { rgb 0.9 } } texture { pigment { checker rgbt 1, rgb 0 scale 0.4 } } pigment { checker rgbt 1, rgb <0.6, 0, 0.6> scale 0.5 }
  translate <2.4, 1, -0.5> }
#declare Stone = texture { pigment { granite color_map { [0 rgb 0.2] [1 rgb 0.9] } scale 0.5 } }
  texture { pigment { bozo color_map { [0.5 rgbt 1] [0.5 rgbt <0.8, 0.2, 0.1, 0.3>] } scale 0.2 } finish { phong 0.5 } }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> texture { Stone } rotate y*30 translate <-0.5, 0, -3.2> }
