// Vermeer demonstration: focal blur (depth of field) on the perspective camera.
// Render with:  vermeer +Ifocal_blur.pov +Ofocal_blur.png +W640 +H480
// The camera focuses on the middle sphere; nearer and farther ones blur.
// POV-Ray's adaptive stopping takes 16 to 80 lens samples per pixel, more
// where the blur is busy (`vermeer render --stats` counts them as lens rays).
#version 3.7;
#include "colors.inc"

global_settings { assumed_gamma 1.0 }
background { color rgb <0.55, 0.7, 0.95> }

camera {
  location <0, 1.2, -7>
  look_at <0, 0.8, 0>
  angle 45
  aperture 1.2             // lens size: 0 is a pinhole
  focal_point <0, 0.8, 0>  // this point is sharp
  blur_samples 16, 80      // fewest and most lens samples
  confidence 0.95
  variance 1/4000
}

light_source { <-6, 12, -8> color rgb <1, 0.95, 0.9> }
light_source { <8, 6, -3> color rgb <0.25, 0.3, 0.4> shadowless }

#declare I = 0;
#while (I < 7)
  sphere {
    <-3.6 + 1.2 * I, 0.5, -4.5 + 1.5 * I>, 0.5
    pigment { color rgb <0.5 + 0.5 * sin(I * 1.3), 0.5 + 0.5 * cos(I * 0.9), 0.3 + I / 10> }
    finish { phong 0.6 phong_size 60 }
  }
  #declare I = I + 1;
#end

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.25 } }
