sphere { 0, 1 pigment { 3 } }
