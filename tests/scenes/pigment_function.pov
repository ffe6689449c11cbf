// reference: psnr 52 ssim 0.999
// Pigment functions ("User-Defined Functions": function { pigment { ... } }):
// a pigment's components read as .red .green .blue .gray .x .t in pigment
// patterns (an average pigment_map per channel, as textures/pigments/
// blkhole.pov does), inlined through another function, and as the surface
// of an isosurface (crackle2.pov's form).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
#declare P = pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [0.5 rgb <0, 1, 0.3>] [1 rgb <0.2, 0, 1>] } scale 2 }
#declare FP = function { pigment { P } }
#declare G = function { FP(x, y, z).gray * 2 }
#declare FC = function { pigment { crackle color_map { [0 rgb 0] [1 rgb 1] } scale 0.4 } }
plane { y, 0 pigment { average pigment_map {
  [function { pow(FP(x, y, z).x, 2.2) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
  [function { pow(FP(x, y, z).green, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
  [function { pow(FP(x, y, z).z, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } } }
sphere { 0, 1 pigment { function { G(x, y, z) * 0.5 } color_map { [0 rgb <1, 1, 0>] [1 rgb <0, 0, 1>] } } translate <-2.2, 1, 0> }
sphere { 0, 1 pigment { function { FP(x * 3, y, z).blue + FP(x, y, z).t } } translate <0, 1, 0> }
isosurface {
  function { y - FC(x, 0, z).red * 0.5 }
  contained_by { box { <-1, -0.1, -1>, <1, 0.8, 1> } }
  max_gradient 6
  pigment { rgb <1, 0.7, 0.4> }
  translate <2.4, 0.2, 0>
}
