#declare A = (1 + 2;
sphere { 0, A }
