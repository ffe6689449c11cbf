sphere { 0, sqrt(-1) }
