// reference: psnr 95 ssim 0.9999
// hollow (POV-Ray 3.7 "Hollow"): fog fills a hollow object's inside but
// not a solid one's. Pairs of clear shapes in a thick fog, the left of
// each pair solid, the right hollow (a sphere, a box, and a CSG union
// made hollow, which makes its parts hollow).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -7> look_at <0, 1, 0> angle 55 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.05, 0.05, 0.15> }
fog { distance 9 color rgb <0.85, 0.8, 0.7> }
plane { -z, -6 pigment { checker rgb 0.1, rgb 0.6 } }
plane { y, 0 pigment { rgb 0.3 } }
#declare Clear = texture { pigment { rgbt <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0.1 phong 0.5 } }
sphere { <-2.6, 1.2, 0>, 1.1 texture { Clear } }
sphere { <-0.4, 1.2, 0>, 1.1 texture { Clear } hollow }
box { <0.6, 0.2, -1>, <1.8, 2.2, 1.5> texture { Clear } }
box { <2.2, 0.2, -1>, <3.4, 2.2, 1.5> texture { Clear } hollow on }
union {
  sphere { <-1.5, 3.2, 1>, 0.6 }
  sphere { <1.5, 3.2, 1>, 0.6 }
  texture { Clear }
  hollow
}
