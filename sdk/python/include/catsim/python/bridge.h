/* The table the Python package's extension (catsim._catsim) offers the `python` plugin: the
 * plugin starts or joins the interpreter, imports catsim._catsim and takes this table from its
 * capsule `_plugin_bridge`; every call below takes the GIL itself. Fields are only appended. */
#ifndef CATSIM_PYTHON_BRIDGE_H
#define CATSIM_PYTHON_BRIDGE_H
#include <catsim/abi.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CATSIM_PYTHON_BRIDGE_CAPSULE "catsim._catsim._plugin_bridge"
#define CATSIM_PYTHON_BRIDGE_VERSION 1u

typedef struct catsim_python_bridge_t {
  uint32_t struct_size;
  uint32_t version;
  /* imports the instance's module (parameter `module`), makes its class (parameter `class`)
     and runs its configure(ctx); NULL with one line in err (file:line of the Python code) */
  void* (*create)(const catsim_host_api_t* host, void* ctx, char* err, size_t errlen);
  /* its step(ctx) */
  int (*step)(void* self, const catsim_step_info_t* info, char* err, size_t errlen);
  /* its shutdown(ctx), when it has one */
  int (*shutdown)(void* self, char* err, size_t errlen);
  void (*destroy)(void* self);
} catsim_python_bridge_t;

#ifdef __cplusplus
}
#endif
#endif
