// reference: psnr 95 ssim 0.999
// The slope pattern: `slope <direction>` and `slope { ... }` with low and
// high ends, `point_at`, `altitude` mixed in by the vectors' lengths, in a
// colour map and as a texture_map's pattern (slopemt_36.pov's way of
// painting mountains), under a layer's normal (the perturbed normal), and
// a rotated texture (the normal is world space: rotation turns only the
// altitude).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> angle 55 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.4 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, -1 pigment { slope y color_map { [0.4 rgb <0.8, 0.2, 0.1>] [0.6 rgb <0.2, 0.6, 0.2>] } } }
// Plain slope against y: the top light, the bottom dark.
sphere { <-3, 1, 0>, 1 pigment { slope y color_map { [0 rgb 0] [1 rgb 1] } } }
// Low and high ends: only normals between them shade across the map.
sphere { <0, 1, 0>, 1 pigment { slope { x, 0.3, 0.7 } color_map { [0 rgb <1, 0, 0>] [0.5 rgb <1, 1, 0>] [1 rgb <0, 0, 1>] } } }
// Towards a point.
sphere { <3, 1, 0>, 1 pigment { slope { point_at <6, 6, -6> } color_map { [0 rgb <0, 0, 0.3>] [1 rgb <1, 1, 0.8>] } } }
#declare Grass = texture { pigment { rgb <0.2, 0.55, 0.15> } }
#declare Rock = texture { pigment { rgb <0.45, 0.4, 0.35> } }
#declare Snow = texture { pigment { rgb 1 } }
// Slope and altitude together as a texture_map's pattern.
torus { 1.3, 0.5 rotate 70*x translate <-2, 1.2, 3.5>
  texture { slope { -y*3, 0, 0.5 altitude y, 0.2, 2.5 }
    texture_map { [0.45 Grass] [0.55 Rock] [0.7 Rock] [0.7 Snow] } } }
// A layer's normal bends the normal the slope reads; the texture rotated.
sphere { <2, 1.2, 3.5>, 1.3
  texture { pigment { slope { y altitude <0, 0.5, 0>, 0, 3 } color_map { [0 rgb <0.1, 0.1, 0.5>] [1 rgb <1, 0.9, 0.5>] } }
    normal { bumps 0.6 scale 0.3 } rotate 30*z } }
