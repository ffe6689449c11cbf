sphere { 0, "big" }
