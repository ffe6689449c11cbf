// reference: psnr 45 ssim 0.998
// julia_fractal (POV-Ray 3.7 "Julia Fractal"): a quaternion z^2 set with
// the default slice, a quaternion z^3 set, a hypercomplex z^2 set and a
// hypercomplex sin set cut by a tilted slice, each transformed; one in a
// CSG intersection with a box (the march's later crossings), shadows on a
// floor. The rough sin set casts no shadow: POV-Ray ignores shadow-ray hits
// closer than 1e-3 (trace.cpp's SHADOW_TOLERANCE), which changes its
// self-shadowing (vermeer offsets shadow rays by the hit's error bound).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.2, 0> angle 60 }
light_source { <-5, 10, -10> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1.3 pigment { checker color rgb 0.9 color rgb 0.5 } }
julia_fractal {
  <-0.083, 0.0, -0.83, -0.025>
  quaternion sqr max_iteration 8 precision 50
  pigment { color rgb <1, 0.6, 0.2> } finish { phong 0.6 }
  rotate <0, 40, 0> translate <-2.3, 0, 0.5>
}
julia_fractal {
  <-0.03, 0.5, -0.2, -0.5>
  max_iteration 8 precision 50 quaternion cube
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.6 }
  rotate <-30, 0, 10> translate <0, 0.1, 1.5>
}
julia_fractal {
  <-0.745, 0, 0.113, 0.05>
  max_iteration 9 precision 20 hypercomplex
  pigment { color rgb <0.9, 0.5, 0.6> } finish { phong 0.9 phong_size 20 }
  scale <0.8, 1.2, 0.8> rotate <135, -30, 0> translate <2.4, 0.2, 0.5>
}
intersection {
  julia_fractal {
    <0.2, 0.1, 0.59, -0.2>
    hypercomplex sin max_iteration 6 precision 30
    slice <0.2, 0, 0.1, 1>, 0.1
  }
  box { <-2, -0.3, -2>, <2, 2, 2> }
  no_shadow
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.5 }
  scale 0.6 translate <0, -0.6, -1.8>
}
