#declare A = 1/0;
