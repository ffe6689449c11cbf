// reference: psnr 90 ssim 0.9999 args +UA
// Output_Alpha (+UA) in a pre-3.7 scene: POV-Ray 3.7 keeps 3.6's rule, and
// nothing behind the objects is seen, sky sphere included (trace.cpp
// ComputeSky); a mirror still shows the background.
#version 3.6;
global_settings { assumed_gamma 1 }
camera { location <0, 1.2, -6> look_at <0, 0.4, 0> angle 50 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.9, 0.5, 0.2> }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.2, 0.3, 1>] [1 rgb 1] } } }
sphere { <-1.2, 0.7, 0>, 0.7 pigment { color rgbt <1, 0.2, 0.2, 0.5> } }
sphere { <0.6, 0.7, 0>, 0.7 pigment { color rgb 0.1 } finish { reflection 0.8 } }
