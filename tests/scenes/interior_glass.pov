// reference: psnr 65 ssim 0.999
// Interiors: refraction by Snell's law (ior), total internal reflection,
// Fresnel reflection from the interior's ior, fade_distance/fade_power/
// fade_color attenuation (reciprocal and exponential), filtered shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.5, -7> look_at <0, 1, 0> }
light_source { <3, 9, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
// Coloured posts behind the glass, so refraction shows.
box { <-4, 0, 3>, <-2.5, 3, 3.5> pigment { color rgb <0.9, 0.2, 0.1> } }
box { <-1.5, 0, 3>, <0, 3, 3.5> pigment { color rgb <0.2, 0.8, 0.2> } }
box { <0.8, 0, 3>, <2.2, 3, 3.5> pigment { color rgb <0.9, 0.9, 0.2> } }
box { <3, 0, 3>, <4.5, 3, 3.5> pigment { color rgb <0.3, 0.3, 0.9> } }
plane { y, 0 pigment { color rgb 0.6 } }
// Clear glass with Fresnel reflection.
sphere { <-2.2, 1, 0>, 1
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior 1.5 } }
// Green glass that fades with distance (reciprocal falloff).
sphere { <0, 1, 0>, 1
  pigment { color rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.1 specular 0.5 roughness 0.01 reflection 0.05 }
  interior { ior 1.33 fade_distance 0.8 fade_power 2 fade_color rgb <0.2, 0.8, 0.3> } }
// Exponential fade, a denser glass, and a little legacy `refraction`.
box { <1.4, 0.01, -0.8>, <3.2, 1.8, 0.6> rotate y*25
  pigment { color rgbf <0.9, 0.7, 1, 0.8> }
  finish { ambient 0.05 diffuse 0.2 reflection { 0.02, 0.3 falloff 2 } }
  interior { ior 1.7 fade_distance 1.5 fade_power 1001 fade_color rgb <0.9, 0.3, 0.9> caustics 0.5 } }
