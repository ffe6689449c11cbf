// reference: psnr 95 ssim 0.999
// fog: constant fog with distance and a filtering colour, ground fog
// (fog_type 2, fog_offset, fog_alt) with turbulence, a declared fog; fog
// over the sky and in reflections, not inside a solid glass sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -10> look_at <0, 1, 0> angle 60 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.2, 0.3, 0.7> }
#declare Haze = fog { distance 40 color rgbf <0.8, 0.8, 0.9, 0.3> }
fog { Haze }
fog { fog_type 2 distance 3 color rgb <0.9, 0.85, 0.8> fog_offset 0.5 fog_alt 0.6 turbulence 0.8 octaves 4 turb_depth 0.4 }
plane { y, 0 pigment { checker rgb 0.2, rgb 0.9 scale 2 } }
sphere { <-2.5, 1, 3>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { reflection 0.4 } }
sphere { <0.5, 1, 8>, 1 pigment { rgb <0.3, 0.8, 0.3> } }
sphere { <2.5, 1, 0>, 1 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.4 } }
box { <-1, 0, 15>, <1, 4, 17> pigment { rgb <0.3, 0.4, 0.9> } }
