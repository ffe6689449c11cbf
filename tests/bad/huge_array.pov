#version 3.7;
#declare A = array[50000][50000];
