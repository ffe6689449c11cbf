// Very uneven tiles, for bench/cluster_balance: most of the image is an
// empty sky (a few microseconds a tile); a cluster of glass and mirror
// spheres under an area light fills one corner (tens of milliseconds).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }
camera { location <0, 1, -8> look_at <0, 1, 0> angle 60 }
background { rgb <0.3, 0.5, 0.9> }
light_source { <-3, 6, -4> rgb 1 area_light 2*x, 2*z, 8, 8 }
plane { y, -1 pigment { checker rgb 1 rgb 0.3 scale 0.5 } translate <3, 0, 0> clipped_by { box { <1, -2, -20>, <20, 0, 20> } } }
#for (I, 0, 5)
  #for (J, 0, 3)
    sphere { <2.2 + 0.55 * I, -0.7 + 0.55 * J, 0.3 * J>, 0.27
      pigment { rgbf <0.9, 0.95, 1, 0.9> } finish { reflection 0.2 phong 0.8 } interior { ior 1.5 } }
  #end
#end
