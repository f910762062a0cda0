// bad_api: an entry table from a future major version of the ABI.
#include <catsim/abi.h>

static const catsim_plugin_api_t kTable = {sizeof(catsim_plugin_api_t),
                                           (99u << 16) | 0u,
                                           "Future",
                                           0,
                                           nullptr,
                                           nullptr,
                                           nullptr,
                                           nullptr,
                                           nullptr,
                                           nullptr,
                                           nullptr,
                                           nullptr};

extern "C" __attribute__((visibility("default"))) const catsim_plugin_api_t* catsim_plugin_entry(void) {
  return &kTable;
}
