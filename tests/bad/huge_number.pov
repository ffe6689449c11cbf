#declare A = 1e400;
sphere { 0, A }
