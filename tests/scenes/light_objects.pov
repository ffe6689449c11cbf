// reference: psnr 35 ssim 0.99
// looks_like ("Looks_like"): an object at the light's location that casts
// no shadow, moved with the light; projected_through ("Projected_through"):
// a light that reaches only what its rays through a ring reach; pigment_pattern
// ("Pigment Pattern") as a
// pigment and as a normal; a filtering box refracting.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -12> look_at <0, 1, 0> angle 50 }
#declare Gold = rgb <0.8, 0.5, 0.2>;
light_source { <0, 2, 0> color rgb 1
  looks_like { sphere { 0, 0.4 pigment { rgb 1 } finish { emission 1 diffuse 0 } } }
  translate <-1, 4, -1> }
light_source { <6, 8, -6> color rgb 0.5 }
#declare Ring = torus { 0.5, 0.15 rotate 90 * x translate <0, 3, -4> }
object { Ring pigment { rgb <0.2, 0.8, 0.3> } }
light_source { <0, 4, -8> color rgb 0.8 projected_through { Ring } }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.6 } }
#declare P = pigment { checker rgb 1, rgb <0.2, 0.4, 0.8> scale 0.5 }
sphere { 0, 1 pigment { pigment_pattern { P } color_map { [0 rgb <0.6, 0, 0>] [1 rgb <1, 1, 0.6>] } }
  translate <-2.5, 1, 0> }
sphere { 0, 1 pigment { rgb 0.8 } normal { pigment_pattern { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.3 } 0.8 }
  finish { phong 0.8 } translate <0, 1, 1.5> }
box { -1, 1 pigment { color Gold filter 0.9 } interior { ior 1.3 } rotate 30 * y translate <2.5, 1.01, 0> }
