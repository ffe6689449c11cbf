#version 3.7;
sphere { 0, 1 pigment { image_map { png "image_map_not_an_image.pov" } } }
