#declare I = 0;
#while (I < 1)
  #declare J = sin(I) * cos(I);
#end
