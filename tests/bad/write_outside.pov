#fopen F "../written.txt" write
#write (F, "x")
