float helperFromLocalFolder() { return 1.0; }
