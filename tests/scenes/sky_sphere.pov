// reference: psnr 95 ssim 0.999
// sky_sphere: a gradient pigment on the sky, a second layer of filtering
// and transmitting bozo clouds over it, the sky rotated and scaled, and
// the background colour showing through where the clouds transmit; a
// mirror sphere reflects the sky.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1.8, 0> angle 70 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.9, 0.3, 0.1> }
#declare Sky = sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.8, 0.9, 1>] [0.5 rgb <0.2, 0.35, 0.9>] [1 rgbt <0, 0.05, 0.4, 0.7>] } }
}
sky_sphere { Sky
  pigment { bozo turbulence 0.3 color_map { [0.4 rgbt <1, 1, 1, 1>] [0.6 rgbf <1, 1, 0.8, 0.5>] [0.8 rgbt <1, 1, 1, 0.6>] [1 rgb 1] }
            scale <0.4, 0.15, 0.4> }
  rotate z*15 scale 1.2
}
plane { y, 0 pigment { checker rgb 0.2, rgb 0.8 } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.9 } }
