// reference: psnr 38 ssim 0.99
// parametric: POV-Ray 3.7 "Parametric Object". A torus with precompute in
// a box container, a sphere cut by a sphere container, a helicoid strip
// transformed, u and v in declared functions, and shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -6> look_at <0, 0.2, 0> angle 50 }
light_source { <4, 9, -6> color rgb 1 }
plane { y, -0.6 pigment { checker rgb 0.8, rgb 0.5 scale 0.7 } }

#declare Ring = function(u, v, R, r) { cos(u) * (R + r * cos(v)) }

parametric {
  function { Ring(u, v, 1, 0.35) },
  function { 0.35 * sin(v) },
  function { sin(u) * (1 + 0.35 * cos(v)) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { box { <-1.4, -0.4, -1.4>, <1.4, 0.4, 1.4> } }
  max_gradient 1.5
  accuracy 0.004
  precompute 12 x, y, z
  pigment { color rgb <1, 0.55, 0.2> }
  finish { specular 0.5 roughness 0.02 }
  translate <-1.1, -0.2, 0.6>
}

// A sphere of radius 0.7; the container (radius 0.6) cuts its outer cap.
parametric {
  function { 0.7 * sin(v) * cos(u) },
  function { 0.7 * cos(v) },
  function { 0.7 * sin(v) * sin(u) }
  <0, 0>, <2 * pi, pi>
  contained_by { sphere { <0.3, 0, 0>, 0.6 } }
  max_gradient 1
  accuracy 0.004
  pigment { color rgb <0.3, 0.6, 1> }
  translate <1.6, 0.1, 0>
}

// A helicoid strip, scaled and rotated.
parametric {
  function { u * cos(3 * v) },
  function { v - 1 },
  function { u * sin(3 * v) }
  <-0.5, 0>, <0.5, 2>
  contained_by { box { <-0.6, -1.1, -0.6>, <0.6, 1.1, 0.6> } }
  max_gradient 3
  accuracy 0.004
  pigment { color rgb <0.4, 0.9, 0.4> }
  scale <1, 0.7, 1>
  rotate 20 * z
  translate <0.4, 0.3, -1.8>
}
