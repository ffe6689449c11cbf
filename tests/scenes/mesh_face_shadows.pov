// reference: psnr 86 ssim 0.9999
// Shadows through mesh faces that wear transparent textures of their own
// (POV-Ray 3.7 "Mesh2", texture_list; ComputeShadowColour filters by each
// face's texture): a mesh2 roof whose faces filter red, filter blue,
// transmit, or are opaque, one face blending corner textures, over a
// floor; the mesh's own texture is opaque.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -3.6> look_at <0, 0.3, 0.3> }
light_source { <0.6, 8, -1.5> color rgb 1 }
light_source { <-4, 3, -5> color rgb 0.25 shadowless }
background { rgb 0.2 }
plane { y, 0 pigment { rgb 0.9 } }

#declare Red = texture { pigment { rgbf <1, 0.2, 0.2, 0.9> } finish { ambient 0 diffuse 0.2 } }
#declare Blue = texture { pigment { rgbf <0.2, 0.4, 1, 0.8> } finish { ambient 0 diffuse 0.2 } }
#declare Clear = texture { pigment { rgbt <1, 1, 1, 0.7> } finish { ambient 0 diffuse 0.2 } }
#declare Solid = texture { pigment { rgb <0.9, 0.8, 0.2> } }

// A 3 x 2 grid of quads at height 1, two faces each.
mesh2 {
  vertex_vectors { 12,
    <-1.5, 0, -1>, <-0.5, 0, -1>, <0.5, 0, -1>, <1.5, 0, -1>,
    <-1.5, 0, 0>, <-0.5, 0, 0>, <0.5, 0, 0>, <1.5, 0, 0>,
    <-1.5, 0, 1>, <-0.5, 0, 1>, <0.5, 0, 1>, <1.5, 0, 1> }
  texture_list { 4, texture { Red }, texture { Blue }, texture { Clear }, texture { Solid } }
  face_indices { 12,
    <0, 1, 5>, 0, <0, 5, 4>, 0, <1, 2, 6>, 1, <1, 6, 5>, 1, <2, 3, 7>, 2, <2, 7, 6>, 2,
    <4, 5, 9>, 3, <4, 9, 8>, 2, <5, 6, 10>, 0, 1, 2, <5, 10, 9>, 2, 1, 0, <6, 7, 11>, <6, 11, 10>, 1 }
  texture { pigment { rgb <0.3, 0.3, 0.3> } }
  translate y * 1
}
