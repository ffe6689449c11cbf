#declare I = 0;
#while (I < 1)
#end
