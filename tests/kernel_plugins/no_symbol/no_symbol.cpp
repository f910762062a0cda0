// no_symbol: forgot CATSIM_PLUGIN.
extern "C" __attribute__((visibility("default"))) int catsim_something_else(void) {
  return 1;
}
