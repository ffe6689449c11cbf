// reference: psnr 65 ssim 0.999
// Faces that wear different textures (POV-Ray 3.7 "Mesh2" and "Mesh"):
// a mesh2 whose faces name one texture_list entry each (one face none: the
// object's texture), a mesh2 whose faces give three indices (the corners'
// textures, blended across the face), and a mesh whose triangles carry
// their own textures (one without: the mesh's).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -4.5> look_at <0, 0.6, 0> }
light_source { <-3, 6, -5> color rgb 1 }
background { rgb 0.2 }
plane { y, 0 pigment { rgb 0.7 } }

#declare Red = texture { pigment { rgb <1, 0.1, 0.1> } }
#declare Blue = texture { pigment { checker rgb <0, 0.4, 1> rgb 1 scale 0.2 } finish { phong 0.6 } }
#declare Green = texture { pigment { rgb <0.2, 0.9, 0.2> } finish { phong 0.4 } }

// A 3 x 2 grid of quads, two faces each.
mesh2 {
  vertex_vectors { 12,
    <0, 0, 0>, <0.5, 0, 0>, <1, 0, 0>, <1.5, 0, 0>,
    <0, 0.5, 0>, <0.5, 0.5, 0>, <1, 0.5, 0>, <1.5, 0.5, 0>,
    <0, 1, 0>, <0.5, 1, 0>, <1, 1, 0>, <1.5, 1, 0> }
  texture_list { 3, texture { Red }, texture { Blue }, texture { Green } }
  face_indices { 12,
    <0, 1, 5>, 0, <0, 5, 4>, 0, <1, 2, 6>, 1, <1, 6, 5>, 1, <2, 3, 7>, 2, <2, 7, 6>, 2,
    <4, 5, 9>, 2, <4, 9, 8>, 1, <5, 6, 10>, <5, 10, 9>, <6, 7, 11>, 0, <6, 11, 10>, 1 }
  texture { pigment { rgb <1, 0.8, 0.2> } }
  rotate y * 15 translate <-1.9, 0.2, 0.4>
}

// Three indices per face: red, green and blue corners, blended.
mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1.2, 0, 0>, <0.6, 1.2, 0>, <0.6, 0.4, -0.9> }
  texture_list { 3, texture { pigment { rgb <1, 0, 0> } }, texture { pigment { rgb <0, 1, 0> } },
                    texture { pigment { rgb <0, 0, 1> } finish { phong 0.5 } } }
  face_indices { 3, <0, 1, 2>, 0, 1, 2, <0, 2, 3>, 0, 2, 1, <2, 1, 3>, 2, 1, 0 }
  rotate y * -25 translate <0.1, 0.05, -0.3>
}

// A mesh's triangles with their own textures.
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0.5, 1.2, 0> texture { Green } }
  triangle { <1, 0, 0>, <1.2, 0, 0.9>, <0.5, 1.2, 0> texture { Blue } }
  triangle { <1.2, 0, 0.9>, <0, 0, 0>, <0.5, 1.2, 0> }
  texture { Red }
  rotate y * 30 translate <1.5, 0, 0.2>
}
