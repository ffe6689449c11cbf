// reference: psnr 68 ssim 0.999
// Dispersion by spectral sampling: a glass prism over black and white
// stripes splits their edges into spectra (dispersion 1.2, the default 7
// bands), a sphere with many bands (dispersion_samples 16), a dispersive
// ball inside a clear one (the ratio of dispersions where the ray leaves
// one into the other), total internal reflection of some bands in the
// prism's corners, and a declared interior.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <4, 10, -6> color rgb 1 }
background { color rgb <0.05, 0.05, 0.08> }
// Stripes behind the glass: every edge between black and white turns into
// a spectrum seen through a dispersive object.
plane { z, 3 pigment { gradient x color_map { [0.5 color rgb 1] [0.5 color rgb 0] } scale 0.4 } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.05 scale 0.5 } }
#declare Flint = interior { ior 1.6 dispersion 1.2 }
// A triangular prism standing on its end.
prism { linear_sweep linear_spline 0, 2.4, 4, <-0.9, -0.5>, <0.9, -0.5>, <0, 1.0>, <-0.9, -0.5>
  rotate -90*x translate <-1.8, 0.1, 0.6>
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.6 reflection { 0.03 } }
  interior { Flint } }
// Many bands: a smoother spectrum.
sphere { <1.6, 1.1, 0.2>, 1
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.6 }
  interior { ior 1.5 dispersion 1.12 dispersion_samples 16 } }
// A dispersive ball inside a clear one.
sphere { <0, 0.5, -1.8>, 0.5
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.3 } }
sphere { <0, 0.5, -1.8>, 0.3
  pigment { color rgbf <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.9 dispersion 1.3 dispersion_samples 5 } }
