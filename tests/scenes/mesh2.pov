// reference: psnr 58 ssim 0.9999
// mesh2: vertex_vectors, face_indices, normal_vectors (smooth), uv_vectors;
// a closed mesh with inside_vector in a difference.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <-5, 10, -6> color White }
plane { y, 0 pigment { color rgb 0.7 } }
// A pyramid, flat shaded.
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  face_indices { 6, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4>, <0, 2, 1>, <0, 3, 2> }
  inside_vector y
  pigment { color Orange }
  rotate 20*y translate <-1.8, 0, 0>
}
// A smooth-shaded ridge from given normals.
mesh2 {
  vertex_vectors { 6, <0, 0, 0>, <1, 1, 0>, <2, 0, 0>, <0, 0, 2>, <1, 1, 2>, <2, 0, 2> }
  normal_vectors { 6, <-1, 1, 0>, <0, 1, 0>, <1, 1, 0>, <-1, 1, 0>, <0, 1, 0>, <1, 1, 0> }
  uv_vectors { 6, <0, 0>, <0.5, 0>, <1, 0>, <0, 1>, <0.5, 1>, <1, 1> }
  face_indices { 4, <0, 1, 4>, <0, 4, 3>, <1, 2, 5>, <1, 5, 4> }
  pigment { color Green } finish { phong 0.6 }
  translate <0.3, 0, -1>
}
difference {
  mesh2 {
    vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
    face_indices { 6, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4>, <0, 2, 1>, <0, 3, 2> }
    inside_vector y
  }
  sphere { <0, 1.2, -0.5>, 0.6 }
  pigment { color Blue }
  scale 0.8 translate <-0.4, 0, 1.8>
}
