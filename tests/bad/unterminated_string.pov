#declare S = "abc;
