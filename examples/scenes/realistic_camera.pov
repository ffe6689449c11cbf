// Vermeer demonstration: the realistic camera (Kolb, Mitchell and Hanrahan
// 1995), a real lens traced surface by surface - here a 50 mm f/2 double
// Gauss (lenses/dgauss50.lens) on 35 mm film, focused on the middle pawn.
// Render with:  vermeer render realistic_camera.pov -o realistic_camera.png +W640 +H480
// Near and far pawns blur as the lens's depth of field says; the corners
// darken where the lens's own apertures cut the light off (vignetting).
// Try stop_diameter 6 (about f/5.6) for a deeper focus. POV-Ray has no such
// camera.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { color rgb <0.6, 0.7, 0.85> }

camera {
  realistic
  lens_file "lenses/dgauss50.lens"
  film_diagonal 43.3              // mm: the diagonal of a 36 x 24 mm frame (the film takes the image's 4:3 shape)
  location <0, 0.35, -2.2>        // scene units are metres (mm_per_unit 1000)
  look_at <0, 0.15, 0>            // the axis, and by default the distance in focus
  blur_samples 16, 64
}

light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 3, -3> color rgb 0.3 shadowless }

plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.2 scale 0.1 } }

#declare Pawn = union {
  sphere { <0, 0.22, 0>, 0.06 }
  cone { <0, 0, 0>, 0.07, <0, 0.2, 0>, 0.025 }
  cylinder { <0, 0, 0>, <0, 0.02, 0>, 0.08 }
}
object { Pawn translate <-0.35, 0, -0.9> pigment { color rgb <0.9, 0.3, 0.2> } }
object { Pawn translate <0, 0, 0> pigment { color rgb <0.3, 0.6, 0.9> } }
object { Pawn translate <0.4, 0, 1.2> pigment { color rgb <0.3, 0.8, 0.3> } }
object { Pawn translate <-0.6, 0, 2.8> pigment { color rgb <0.9, 0.8, 0.3> } }
