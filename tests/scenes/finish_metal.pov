// reference: psnr 90 ssim 0.999
// Finish: metallic highlights, reflection { min, max falloff exponent
// metallic }, reflection_exponent, albedo, diffuse backside, emission,
// iridescence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, 6> color rgb <0.4, 0.4, 0.5> }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { color rgb <0.7, 0.6, 0.5> } finish { reflection { 0, 0.6 falloff 3 } } }
// A back wall lit from behind by the second light: diffuse backside.
plane { z, 4 pigment { color rgb <0.2, 0.5, 0.3> } finish { diffuse 0.5, 0.6 } }
// Gold: metallic highlights and reflection tinted by the pigment.
sphere { <-2.5, 1, 0>, 1 pigment { color rgb <1, 0.75, 0.3> }
  finish { ambient 0.05 diffuse 0.3 phong 0.9 phong_size 60 metallic reflection { 0.3, 0.8 metallic exponent 1.5 } } }
// Albedo-normalised diffuse with brilliance; specular albedo.
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.3> }
  finish { diffuse albedo 0.7 brilliance 2 specular albedo 0.4 roughness 0.02 reflection 0.2 reflection_exponent 0.7 } }
// Iridescent, glowing a little.
sphere { <2.5, 1, 0>, 1 pigment { color rgb <0.3, 0.4, 0.9> }
  finish { emission 0.1 diffuse 0.6 irid { 0.4 thickness 0.25 } phong 0.5 } }
