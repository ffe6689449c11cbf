// reference: psnr 46 ssim 0.998
// image_map: PNG (with alpha), TGA, EXR and JPEG files; planar,
// spherical, cylindrical and torus map_type; interpolate 2, 3 and 4;
// once; filter all, transmit all; uv_mapping on a sphere, a box, a torus.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -9> look_at <0, 1, 0> angle 50 }
light_source { <-5, 12, -8> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { image_map { png "test.png" interpolate 2 } rotate x*90 scale 4 } }
// The alpha image once, over a checker seen through it.
box { <-4, 0, 3>, <-1.5, 2.5, 3.1> pigment { image_map { png "images/alpha.png" once } scale 2.5 translate <-4, 0, 0> } }
box { <-4, 0, 3.2>, <-1.5, 2.5, 3.3> pigment { checker rgb 1, rgb 0 scale 0.25 } }
box { <-1.2, 0, 3>, <1.2, 2.4, 3.1> pigment { image_map { tga "images/checker.tga" interpolate 3 } scale 2.4 translate <-1.2, 0, 0> } }
box { <1.5, 0, 3>, <4, 1.25, 3.1> pigment { image_map { exr "images/ramp.exr" interpolate 4 } scale <2.5, 1.25, 1> translate <1.5, 0, 0> } }
box { <1.5, 1.3, 3>, <4, 2.5, 3.1> pigment { image_map { jpeg "images/ramp.jpg" filter all 0.5 } scale <2.5, 1.2, 1> translate <1.5, 1.3, 0> } }
sphere { 0, 0.8 pigment { uv_mapping image_map { png "povmap.png" } } rotate y*40 translate <-3, 0.8, 0> }
sphere { 0, 0.8 pigment { image_map { png "povmap.png" map_type 1 interpolate 2 } } rotate y*-30 translate <-1.1, 0.8, -1> }
cylinder { <0, 0, 0>, <0, 1, 0>, 0.6 pigment { image_map { png "test.png" map_type 2 transmit all 0.3 } } translate <0.8, 0, -1.2> }
torus { 0.55, 0.25 pigment { image_map { png "povmap.png" map_type 5 } scale 1 } rotate x*-50 translate <2.6, 0.9, -1.2> }
box { -0.5, 0.5 texture { uv_mapping pigment { image_map { png "test.png" } } } rotate <20, 35, 0> translate <-1.4, 2.5, 0.8> }
torus { 0.5, 0.2 pigment { uv_mapping checker rgb 1, rgb <0, 0, 1> scale <0.05, 0.1, 1> } rotate x*-60 translate <1.2, 2.4, 0.8> }
