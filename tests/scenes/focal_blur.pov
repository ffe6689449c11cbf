// reference: psnr 37 ssim 0.95
// Focal blur on the perspective camera: aperture, focal_point, blur_samples
// min and max, confidence and variance. POV-Ray's lens samples and ours
// differ (its fixed hexagonal grids, our stratified sequence), so the
// bounds are statistical: both converge on the same blur.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 1.5, -6>
  look_at <0, 1, 0>
  angle 50
  aperture 0.8
  focal_point <0, 1, 0>
  blur_samples 20, 60
  confidence 0.95
  variance 1/2000
}
light_source { <-5, 10, -8> color White }
#declare I = 0;
#while (I < 5)
  sphere { <-3 + 1.5 * I, 0.6, -2 + 2 * I>, 0.6 pigment { color rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(I), I / 5> } }
  #declare I = I + 1;
#end
box { <-0.5, 0, -0.5>, <0.5, 2, 0.5> pigment { checker color rgb <0.9, 0.8, 0.3> color rgb <0.2, 0.2, 0.6> scale 0.25 } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } }
background { color rgb <0.3, 0.4, 0.7> }
