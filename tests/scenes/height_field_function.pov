// reference: psnr 72 ssim 0.9999
// height_field sampled from a function (POV-Ray 3.7 "Height Field",
// `function W, H { ... }`): a float function (smooth), a pigment function
// as the example scenes write them (its grey is the height), and a float
// function past 1, whose 16-bit samples wrap round to 0; shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -3.4> look_at <0, 0.1, 0.2> angle 60 }
light_source { <-4, 8, -5> color rgb 1 }
light_source { <5, 4, -4> color rgb 0.3 shadowless }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -0.01 pigment { checker color rgb 0.9 color rgb 0.5 scale 0.5 } }

height_field {
  function 60, 50 { 0.45 + 0.3 * sin(x * 9) * cos(y * 7) }
  smooth
  pigment { rgb <0.85, 0.7, 0.45> }
  scale <1.2, 0.6, 1.2> translate <-1.9, 0, -0.4>
}

#declare Bumps = pigment { bozo color_map { [0 rgb <0.1, 0.3, 0.2>] [1 rgb <1, 0.9, 0.6>] } scale 0.15 }
height_field {
  function 90, 90 { pigment { Bumps } }
  pigment { rgb <0.4, 0.7, 0.9> } finish { phong 0.4 }
  scale <1.2, 0.5, 1.2> translate <-0.6, 0, -0.4>
}

height_field {
  function 24, 16 { 1.3 * x + 0.2 * y }
  pigment { rgb <0.9, 0.45, 0.4> }
  scale <1.2, 0.5, 1.2> translate <0.7, 0, -0.4>
}
