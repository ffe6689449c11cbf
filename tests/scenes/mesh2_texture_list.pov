// reference: psnr 80 ssim 0.9999
// mesh2's texture_list (POV-Ray 3.7 "Mesh2") where every face names the
// same texture (as the mesh_camera demos' meshes do): the faces wear it,
// its checker in the mesh's space (moved by the transforms after it); a
// second mesh uses three indices per face, all the same.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -5> color rgb 1 }
background { rgb 0.2 }
plane { y, 0 pigment { rgb 0.7 } }
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.5, 0>, <-1, 1.5, 0> }
  texture_list { 2, texture { pigment { rgb <1, 0, 0> } }, texture { pigment { checker rgb <0, 0.5, 1> rgb 1 scale 0.25 } finish { phong 0.5 } } }
  face_indices { 2, <0, 1, 2>, 1, <0, 2, 3>, 1 }
  rotate y * 20 translate <-0.8, 0, 0.3>
}
mesh2 {
  vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0.5, 1.2, 0>, <0.5, 0.4, -0.8> }
  texture_list { 1, texture { pigment { rgb <0.3, 0.9, 0.3> } finish { phong 0.8 } } }
  face_indices { 3, <0, 1, 2>, 0, 0, 0, <0, 2, 3>, 0, 0, 0, <2, 1, 3>, 0, 0, 0 }
  scale 1.2 rotate y * -30 translate <0.8, 0, -0.2>
}
