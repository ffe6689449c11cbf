// reference: psnr 55 ssim 0.9995
// (90 dB before shadow rays left smooth triangles from the curved surface
// their normals describe, Hanika 2021: the octahedron's terminator now shows
// no facets, where POV-Ray 3.7's does - docs/robustness.md section 9)
// mesh with inline triangles: a flat pyramid, a smooth octahedron
// (smooth_triangle normals pointing away from the centre), and a closed
// mesh with inside_vector cut by a sphere in a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } }
#declare A = <-1, 0, -1>; #declare B = <1, 0, -1>; #declare C = <1, 0, 1>; #declare D = <-1, 0, 1>; #declare T = <0, 1.5, 0>;
mesh {
  triangle { A, B, T } triangle { B, C, T } triangle { C, D, T } triangle { D, A, T }
  triangle { A, B, C } triangle { A, C, D }
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.5 }
  rotate <0, 20, 0> translate <-2.3, -1, 0.5>
}
#declare X1 = <1, 0, 0>; #declare X0 = <-1, 0, 0>; #declare Y1 = <0, 1, 0>; #declare Y0 = <0, -1, 0>; #declare Z1 = <0, 0, 1>; #declare Z0 = <0, 0, -1>;
mesh {
  smooth_triangle { X1, X1, Y1, Y1, Z1, Z1 } smooth_triangle { Z1, Z1, Y1, Y1, X0, X0 }
  smooth_triangle { X0, X0, Y1, Y1, Z0, Z0 } smooth_triangle { Z0, Z0, Y1, Y1, X1, X1 }
  smooth_triangle { X1, X1, Y0, Y0, Z1, Z1 } smooth_triangle { Z1, Z1, Y0, Y0, X0, X0 }
  smooth_triangle { X0, X0, Y0, Y0, Z0, Z0 } smooth_triangle { Z0, Z0, Y0, Y0, X1, X1 }
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.6 }
  rotate <0, 30, 0> translate <0, 0, 0.8>
}
difference {
  mesh {
    triangle { A, B, T } triangle { B, C, T } triangle { C, D, T } triangle { D, A, T }
    triangle { A, B, C } triangle { A, C, D }
    inside_vector y
  }
  sphere { <0, 1, -1>, 0.8 }
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 }
  rotate <0, -30, 0> translate <2.3, -1, 0.2>
}
