// reference: psnr 90 ssim 0.999
// tiling 1 to 24 (POV-Ray 3.7's periodic tilings) on tiles of a floor seen
// from above, each with a colour map that shows its kinds (the map's
// steps at k / kinds) and their grading towards the edges; one tiling as a
// normal, one rotated and scaled, one read through frequency and a wave.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 20, 0> sky z look_at <0, 0, 0> right x * 28 up z * 21 }
light_source { <-6, 30, -10> color rgb 1 }
background { color rgb <0.2, 0.2, 0.25> }

// A map that steps through K kinds, each from a colour at its inside to
// white at its edges.
#declare Hues = array[6] {<0.7, 0.1, 0.1>, <0.1, 0.6, 0.1>, <0.1, 0.2, 0.8>, <0.7, 0.6, 0.1>, <0.6, 0.1, 0.6>, <0.1, 0.6, 0.6>};
#macro Kinds(K)
  color_map {
    #local I = 0;
    #while (I < K)
      #local C = Hues[mod(I, 6)];
      [I / K rgb C]
      [(I + 0.999) / K rgb C * 0.3 + 0.7]
      #local I = I + 1;
    #end
  }
#end

#declare Kinds_Of = array[25] {0, 1, 1, 2, 1, 3, 2, 2, 3, 3, 1, 3, 3, 3, 5, 2, 3, 6, 2, 3, 3, 6, 3, 3, 5};

#declare N = 1;
#while (N <= 24)
  #declare Col = mod(N - 1, 6);
  #declare Row = div(N - 1, 6);
  box { <-1.9, -0.1, -1.9>, <1.9, 0, 1.9>
    pigment { tiling N Kinds(Kinds_Of[N]) scale 0.5 translate <0.3 * N, 0, 0.17 * N> }
    finish { ambient 0.3 diffuse 0.7 }
    translate <-12 + Col * 4, 0, 6 - Row * 4>
  }
  #declare N = N + 1;
#end

// As a normal, rotated, and through a wave.
box { <-1.9, -0.1, -1.9>, <1.9, 0, 1.9>
  pigment { rgb <0.9, 0.8, 0.6> }
  normal { tiling 16, 0.8 scale 0.4 }
  finish { phong 0.6 phong_size 30 }
  translate <12, 0, 6>
}
box { <-1.9, -0.1, -1.9>, <1.9, 0, 1.9>
  pigment { tiling 5 Kinds(3) rotate y * 20 scale 0.6 }
  translate <12, 0, 2>
}
box { <-1.9, -0.1, -1.9>, <1.9, 0, 1.9>
  pigment { tiling 2 frequency 3 sine_wave color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb 1] } scale 0.7 }
  translate <12, 0, -2>
}
