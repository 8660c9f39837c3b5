// A shared library without forage's entry points.
extern "C" int something_else(void) {
  return 1;
}
