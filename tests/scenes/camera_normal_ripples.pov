// reference: psnr 50 ssim 0.999
// Camera ray perturbation ("Camera Ray Perturbation"): the camera's normal
// pattern, read at the screen point (x0, y0, 0), tilts each camera ray as
// it would tilt a surface normal - here ripples, as through wavy glass.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.3, 0.5, 0.8> }
camera {
  location <0, 2, -6>
  look_at <0, 0.8, 0>
  normal { ripples 0.35 frequency 6 translate <0.1, 0.05, 0> }
  rotate <0, 10, 0>
}
light_source { <4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1, color rgb <0.15, 0.2, 0.15> } }
sphere { <-1, 1, 0>, 1 pigment { color rgb <1, 0.35, 0.2> } finish { phong 0.6 } }
box { <0.6, 0, -0.6>, <2, 1.4, 0.8> pigment { color rgb <0.3, 0.7, 1> } }
cylinder { <-3, 0, 2>, <-3, 3, 2>, 0.3 pigment { color rgb <0.9, 0.9, 0.2> } }
