// reference: psnr 80 ssim 0.9999
// A mesh's triangles with a texture per corner (POV-Ray 3.7 "Mesh":
// `triangle { a, b, c texture_list { T1, T2, T3 } }`), lit and blended by
// the barycentric weights; one corner texture transparent, so the shadow
// on the floor is blended too. A triangle with one texture and one with
// the mesh's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.8, -4> look_at <0, 0.6, 0> }
light_source { <-2, 6, -5> color rgb 1 }
background { rgb 0.2 }
plane { y, 0 pigment { rgb 0.8 } }

#declare R = texture { pigment { rgb <1, 0.1, 0.1> } finish { phong 0.5 } }
#declare G = texture { pigment { rgb <0.1, 0.9, 0.2> } }
#declare B = texture { pigment { rgb <0.1, 0.3, 1> } }
#declare T = texture { pigment { rgbf <1, 1, 0.3, 0.9> } }

mesh {
  triangle { <-1.6, 0.2, 0>, <-0.2, 0.2, 0>, <-0.9, 1.6, 0> texture_list { R, G, B } }
  triangle { <0.1, 0.2, 0>, <1.6, 0.2, 0.3>, <0.8, 1.6, -0.2> texture_list { T, R, G } }
  triangle { <-1.6, 0.2, 0>, <-0.9, 1.6, 0>, <-1.4, 1.2, 1> texture { B } }
  triangle { <-0.2, 0.2, 0>, <0.1, 0.2, 0>, <-0.05, 1.4, 0.5> }
  texture { pigment { rgb 0.9 } }
  rotate y * 10
}
