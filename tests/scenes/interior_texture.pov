// reference: psnr 53 ssim 0.999
// interior_texture: the inner side of a surface wears its own texture
// where the ray meets it from inside - seen through holes in the outer
// texture (clear stripes), in a cut-open ball (clipped_by), on a CSG whose
// children inherit it, in a declared material, and in the shadows it lets
// through.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 1, 0> angle 50 }
light_source { <-6, 12, -8> color rgb 1 }
background { color rgb <0.25, 0.3, 0.4> }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.5 } }
// Clear stripes in the outside: the inside shows through them.
sphere { <-3, 1.2, 0>, 1.2
  texture { pigment { gradient y color_map { [0.5 rgb <0.9, 0.85, 0.7>] [0.5 rgbt <1, 1, 1, 1>] } scale 0.5 } }
  interior_texture { pigment { rgb <0.1, 0.3, 0.9> } finish { phong 0.6 } } }
// A ball cut open at the top: its inner side in another colour and normal.
sphere { <0, 1.2, 0>, 1.2
  texture { pigment { rgb <0.5, 0.4, 1> } }
  interior_texture { pigment { rgb <1, 0.7, 0> } normal { bumps 0.7 scale 0.15 } }
  clipped_by { plane { y, 1.6 } } }
// A union: both children inherit its interior_texture.
union {
  sphere { <2.6, 1, 0.5>, 0.9 }
  box { <2.8, 0.2, -1.4>, <4.2, 1.6, -0.2> }
  texture { pigment { rgbf <0.9, 1, 0.9, 0.8> } }
  interior_texture { pigment { rgbf <1, 0.2, 0.2, 0.6> } }
  interior { ior 1.2 } }
#declare Shell = material { texture { pigment { rgb <0.2, 0.8, 0.3> } } interior_texture { pigment { rgb <0.9, 0.9, 0.2> } } }
sphere { <0, 0.6, -3>, 0.6 material { Shell } clipped_by { box { <-1, -1, -0.1>, <1, 1, 1> translate <0, 0.6, -3> } } }
