// reference: psnr 39 ssim 0.99
// area_illumination: every point of an area light's grid lights the
// surface from its own direction (its own diffuse angle and highlight),
// with a 1 / (size1 size2) share; a large light close to shiny objects
// shows the grid in the highlights; a faded spotlight's points fade and
// leave the cone each by its own position; a circular oriented light; a
// face turned away from a light's centre still lit by its near points;
// one light without it for comparison.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -10> look_at <0, 0.8, 0> angle 50 }
light_source { <-3, 5, -3> color rgb 0.7 area_light <6, 0, 0>, <0, 6, 0>, 5, 5 adaptive 1 area_illumination on }
light_source { <5, 6, 2> color rgb 0.6 spotlight point_at <2, 0, 0> radius 15 falloff 25 tightness 5
  fade_distance 6 fade_power 2 area_light <3, 0, 0>, <0, 0, 3>, 4, 4 adaptive 0 area_illumination }
light_source { <0, 3, 6> color rgb 0.4 area_light <3, 0, 0>, <0, 3, 0>, 3, 3 circular orient area_illumination on }
light_source { <-6, 8, -8> color rgb 0.2 area_light <2, 0, 0>, <0, 0, 2>, 3, 3 adaptive 0 }
background { color rgb <0.2, 0.25, 0.35> }
plane { y, 0 pigment { rgb 0.8 } finish { specular 0.3 roughness 0.05 } }
sphere { <-2, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 40 } }
sphere { <2, 1, -0.5>, 1 pigment { rgb <0.3, 0.5, 0.9> } finish { specular 0.6 roughness 0.02 metallic } }
box { <-0.6, 0, 1.5>, <0.6, 2.5, 2.7> pigment { rgb <0.3, 0.8, 0.3> } finish { brilliance 2 } rotate y * 35 }
// A wall whose face towards the camera turns from the first light's
// centre: lit only by the points beyond its plane.
box { <-0.1, 0, -1>, <0.1, 1.5, 1> pigment { rgb 0.9 } rotate y * -75 translate <-3.6, 0, -3> }
