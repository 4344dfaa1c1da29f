// Line 1: a helper with a deliberate error on line 4.
float helperValue() {
  float a = 1.0;
  float b = undefined_symbol_on_line_4;
  return a + b;
}
