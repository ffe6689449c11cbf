// reference: psnr 90 ssim 0.9999
// poly, cubic and quartic (POV-Ray's coefficient order): a quartic torus
// (R = 1, r = 0.35, expanded), the monkey saddle z = x^3 - 3xy^2 as a cubic
// in a box, an order-5 poly (two concentric spheres and a plane) cut open
// by a box, and an order-6 poly (three spheres multiplied) with sturm;
// shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.5 } }
quartic {
  <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.245,
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      1, 0, 0, 2, 0, 1.755, 0, 0, 0, 0,
      1, 0, -2.245, 0, 0.77000625>
  bounded_by { sphere { 0, 1.4 } }
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 }
  rotate <70, 0, 20> translate <-2.6, 0, 1>
}
intersection {
  cubic {
    <1, 0, 0, 0, -3, 0, 0, 0, 0, 0,
        0, 0, 0, 0, 0, 0, 0, 0, -1, 0>
  }
  box { -1, 1 }
  pigment { color rgb <0.9, 0.2, 0.2> } finish { phong 0.4 }
  rotate <-90, 0, 0> rotate <0, 25, 0> scale 0.8 translate <0.2, -0.2, 2.2>
}
intersection {
  poly { 5,
    <1, 0, 0, -0.5, 2, 0, 0, 2, 0, -5,
        0, 0, -1, 0, 0, 0, 0, -1, 0, 2.5,
        1, 0, 0, 2, 0, -5, 0, 0, 0, 0,
        1, 0, -5, 0, 4, 0, 0, -0.5, 0, 0,
        0, 0, -1, 0, 2.5, 0, 0, 0, 0, 0,
        0, -0.5, 0, 2.5, 0, -2>
  }
  box { <-2.2, -0.8, -2.2>, <2.2, 0.8, 0> }
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 }
  scale 0.55 rotate <0, -30, 0> translate <2.6, -0.3, 0.6>
}
poly { 6,
  <1, 0, 0, 0.2, 3, 0, -1.8, 3, -1.2, -0.7525,
      0, 0, 0.4, 0, 0, -1.44, 0, 0.4, -1.92, 1.928,
      3, 0, -3.6, 6, -2.4, 1.375, 0, -3.6, 2.88, 1.818,
      3, -2.4, 0.735, -0.688, -0.704075, 0, 0, 0.2, 0, 0,
      -1.44, 0, 0.4, -1.92, 0.488, 0, 0, -1.44, 5.76, -1.3176,
      0, 0.2, -1.92, -0.792, -1.4528, 0.25185, 1, 0, -1.8, 3,
      -1.2, 2.1275, 0, -3.6, 2.88, -2.502, 3, -2.4, 3.615, -1.648,
      1.505125, 0, -1.8, 2.88, -2.502, 1.8432, -0.864, 1, -1.2, 1.4875,
      -1.648, 1.095525, -0.5632, 0.354>
  sturm
  clipped_by { sphere { 0, 3 } }
  pigment { color rgb <0.3, 0.9, 0.4> } finish { phong 0.5 }
  translate <0, -0.3, -1.6>
}
