#declare S = "café";
