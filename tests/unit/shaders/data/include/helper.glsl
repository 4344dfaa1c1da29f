float helperFromIncludeFolder() { return 0.0; }
