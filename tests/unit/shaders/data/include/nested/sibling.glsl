float siblingValue() { return 3.0; }
