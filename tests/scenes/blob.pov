// reference: psnr 90 ssim 0.9999
// blob: sphere and cylinder components (hemispherical ends), strength
// with and without the keyword, a negative component carving a dent, a
// scaled (ellipsoid) component, POV-Ray 3.1's `component`, sturm, and a
// blob cut by a box in an intersection; shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.5 } }
blob {
  threshold 0.5
  sphere { <-1, 0, 0>, 1, 2 }
  cylinder { <-1, 0, 0>, <1.2, 0, 0>, 0.5, strength 1 }
  cylinder { <0, -1, 0>, <0, 1.3, 0>, 0.45, 1 }
  sphere { <-1, 0.9, -0.6>, 0.7, -3 }
  pigment { color rgb <0.9, 0.2, 0.2> } finish { phong 0.6 }
  rotate <0, 30, 0> translate <-2.2, 0, 0.8>
}
blob {
  threshold 0.6
  component 1.0, 1.0, < 0.75,   0,       0>
  component 1.0, 1.0, <-0.375,  0.64952, 0>
  component 1.0, 1.0, <-0.375, -0.64952, 0>
  sphere { 0, 0.8, 1 scale <1, 1, 2.5> translate <0, 0, 0> }
  sturm
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.4 }
  rotate <-60, 20, 0> translate <0.4, 0, 1.6>
}
intersection {
  blob {
    threshold 0.4
    sphere { <0, 0, 0>, 1.2, 1 }
    sphere { <0.9, 0.3, 0>, 0.9, 1 }
    sphere { <-0.5, 0.7, 0.3>, 0.8, 1.5 }
  }
  box { <-2, -2, -2>, <2, 2, 0> }
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 }
  rotate <0, -40, 0> translate <2.4, -0.2, -0.4>
}
