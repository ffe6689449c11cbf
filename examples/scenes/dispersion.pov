// Vermeer demonstration: dispersion (POV-Ray 3.7's `interior { dispersion
// D dispersion_samples N }`): each refracted ray is split into N bands of
// the visible spectrum, each bent by its own index of refraction.
// Render with:  vermeer render dispersion.pov -o dispersion.png +W640 +H480 +A0.1
// A flint-glass prism and a crystal ball in front of a striped wall: the
// stripes' edges break into spectra. `vermeer sweep dispersion.pov --vary
// dispersion=1,2,3,5,7,10,14` shows what the bands cost and buy
// (docs/accuracy.md); 1 is the RGB render, dispersion ignored.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.6, -6.5> look_at <0, 0.9, 0> angle 52 }
light_source { <-4, 9, -6> color rgb 1 }
light_source { <5, 6, -2> color rgb 0.35 }
background { color rgb <0.04, 0.04, 0.06> }

// Fine black and white stripes behind the glass.
plane { z, 3 pigment { gradient x color_map { [0.5 color rgb 1] [0.5 color rgb 0.02] } scale 0.3 } }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.1 scale 0.6 } finish { diffuse 0.7 } }

#declare Flint = interior { ior 1.62 dispersion 1.15 }

// A triangular prism, its long edge along x.
prism { linear_sweep linear_spline -1.3, 1.3, 4, <0.6, -0.45>, <0.6, 0.45>, <-0.75, 0>, <0.6, -0.45>
  rotate -90*z rotate -20*y translate <-1.3, 0.6, -0.2>
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.7 phong_size 80 reflection { 0.02, 0.4 fresnel on } conserve_energy }
  interior { Flint } }

// A crystal ball, dispersing less but with more bands.
sphere { <1.5, 1.05, 0.2>, 1
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.7 phong_size 80 reflection { 0.02, 0.4 fresnel on } conserve_energy }
  interior { ior 1.52 dispersion 1.08 dispersion_samples 9 } }
