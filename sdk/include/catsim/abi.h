/* catsim plugin ABI: the only contract between the host and a plugin library.
 *
 * A plugin exports one C symbol, `catsim_plugin_entry`, returning a table that
 * starts with struct_size and api_version. The host refuses a different major
 * version and ignores fields beyond struct_size, so fields are only ever
 * appended. The host hands each plugin instance a catsim_host_api_t with the
 * same rule. Every call returns 0 on success; on failure a plugin writes a
 * one-line reason into `err` (at most errlen bytes including the NUL).
 * C++ authors never touch this: see catsim/plugin.hpp. */
#ifndef CATSIM_ABI_H
#define CATSIM_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CATSIM_API_VERSION_MAJOR 1
#define CATSIM_API_VERSION_MINOR 4
#define CATSIM_API_VERSION ((uint32_t)((CATSIM_API_VERSION_MAJOR << 16) | CATSIM_API_VERSION_MINOR))
#define CATSIM_PLUGIN_ENTRY_SYMBOL "catsim_plugin_entry"

/* the size of every `err` buffer either side passes: a one-line reason fits */
#define CATSIM_ERROR_LENGTH 512

/* non-zero when a table of type `type` at `ptr` is large enough to hold `field`
 * (a table from an older peer ends before the fields appended after it) */
#define CATSIM_ABI_HAS(ptr, type, field) ((ptr)->struct_size >= offsetof(type, field) + sizeof(((const type*)0)->field))

/* what a hook receives each time it runs */
typedef struct catsim_step_info_t {
  int64_t sim_time_ns; /* simulation time reached after this tick */
  int64_t dt_ns;       /* simulation time since this instance last ran */
  uint64_t iteration;  /* host tick counter, 1 for the first tick */
  uint8_t paused;      /* non-zero while the simulation is paused */
} catsim_step_info_t;

/* what travels with every received message */
typedef struct catsim_msg_info_t {
  int64_t sim_time_ns; /* simulation time at which it was published */
  uint64_t seq;        /* per-publisher sequence number, from 0 */
  uint32_t size;       /* bytes of the chunk that are in use */
} catsim_msg_info_t;

typedef enum catsim_param_type_t {
  CATSIM_PARAM_BOOL = 0,   /* out: uint8_t */
  CATSIM_PARAM_INT = 1,    /* out: int64_t */
  CATSIM_PARAM_DOUBLE = 2, /* out: double */
  CATSIM_PARAM_STRING = 3  /* out: const char* (host-owned, valid for the instance's life) */
} catsim_param_type_t;

typedef enum catsim_log_level_t {
  CATSIM_LOG_DEBUG = 0,
  CATSIM_LOG_INFO = 1,
  CATSIM_LOG_WARN = 2,
  CATSIM_LOG_ERROR = 3
} catsim_log_level_t;

/* services the host offers a plugin instance; `ctx` identifies the instance */
typedef struct catsim_host_api_t {
  uint32_t struct_size;
  uint32_t api_version;
  void (*log)(void* ctx, int level, const char* text);
  /* 0: found and of that type; 1: not declared; 2: declared with another type */
  int (*param)(void* ctx, const char* name, int type, void* out);
  const char* (*robot)(void* ctx); /* "" when the instance has no robot */
  const char* (*instance_name)(void* ctx);
  uint64_t (*seed)(void* ctx); /* per instance, derived from the run's seed */
  /* channels: NULL with a reason in err when refused (undeclared topic, type mismatch) */
  void* (*advertise)(void* ctx, const char* topic, const char* type, const char* md5, char* err, size_t errlen);
  void* (*subscribe)(void* ctx, const char* topic, const char* type, const char* md5, char* err, size_t errlen);
  void* (*loan)(void* pub, size_t size, char* err, size_t errlen);
  int (*publish)(void* pub, void* payload, size_t used);
  void (*discard)(void* pub, void* payload);
  /* 1: a message was taken; 0: none waiting */
  int (*take)(void* sub, const void** payload, catsim_msg_info_t* info);
  void (*release)(void* sub, const void* payload);
  void (*request_stop)(void* ctx, const char* reason);
  /* the resolved name of a topic as the instance wrote it ("~/vel" -> "/ego/vel") */
  const char* (*resolve)(void* ctx, const char* topic);
  /* since 1.1: the scenario's vehicles, validated against the manifests' vehicle_params */
  int (*vehicle_count)(void* ctx);
  const char* (*vehicle_robot)(void* ctx, int index);
  int (*vehicle_topics)(void* ctx, int index); /* 1 when its per-vehicle channels exist */
  int (*vehicle_param)(void* ctx, int index, const char* name, int type, void* out); /* as param() */
  int (*has_subscribers)(void* pub); /* 1 when anything (in any process) subscribes */
  /* the instance's resolved subscriptions (with subscribes_all: every channel) */
  int (*subscription_count)(void* ctx);
  const char* (*subscription_topic)(void* ctx, int index);
  const char* (*subscription_type)(void* ctx, int index);
  /* since 1.2: the run's base tick, and the sim time it ends at (0: no set end, until stopped) */
  int64_t (*step_ns)(void* ctx);
  int64_t (*end_ns)(void* ctx);
  /* since 1.2: waits up to timeout_ns for a message on sub (from the host or another process);
     1 when one may be waiting (take it), 0 at the timeout or when the run is stopping */
  int (*wait)(void* sub, int64_t timeout_ns);
  /* since 1.2: 1 once the run is being stopped (a signal, a stop request): a long configure
     may return early, its work unfinished (the host then shuts the instance down, no error) */
  int (*stopping)(void* ctx);
  /* since 1.3: runs fn(arg, begin, end) over [0, n) in blocks of at least `grain` indices on
     the host's threads, the same block on the same thread call after call, and returns when
     every block has returned; fn(arg, 0, n) at once when the host keeps to one thread. fn
     must not throw and must touch only what its indices own */
  void (*parallel_for)(void* ctx, size_t n, size_t grain, void (*fn)(void* arg, size_t begin, size_t end), void* arg);
  /* since 1.3: publishes a copy of `size` bytes at `data` (loan, copy and publish in one call);
     0, or non-zero with the reason in err (too big for the channel, the pool exhausted) */
  int (*publish_copy)(void* pub, const void* data, size_t size, char* err, size_t errlen);
  /* since 1.3: copies the oldest waiting message (latest != 0: the newest, dropping the older
     ones) into out, its first `size` bytes (zeros past its end), and gives its chunk back at
     once: take and release in one call, for small messages; 1 when one was waiting, else 0 */
  int (*take_copy)(void* sub, void* out, size_t size, int latest, catsim_msg_info_t* info);
  /* since 1.4: the number of the instance's host in this process (1, 2, ... as hosts are made,
     never reused): what belongs to one run and not the process, such as the sensors' ray-cast
     scene, is kept per host by it (an embedding program may run several hosts at once) */
  uint64_t (*host_id)(void* ctx);
} catsim_host_api_t;

enum {
  CATSIM_HOOK_CONFIGURE = 1u << 0,
  CATSIM_HOOK_PRE_STEP = 1u << 1,
  CATSIM_HOOK_STEP = 1u << 2,
  CATSIM_HOOK_POST_STEP = 1u << 3,
  CATSIM_HOOK_RESET = 1u << 4,
  CATSIM_HOOK_SHUTDOWN = 1u << 5
};

typedef int (*catsim_step_fn)(void* self, const catsim_step_info_t* info, char* err, size_t errlen);

/* what a plugin library exports */
typedef struct catsim_plugin_api_t {
  uint32_t struct_size;
  uint32_t api_version;
  const char* class_name; /* the C++ class registered, for messages */
  uint32_t hooks;         /* CATSIM_HOOK_* bits the plugin implements */
  void* (*create)(const catsim_host_api_t* host, void* ctx, char* err, size_t errlen);
  int (*configure)(void* self, char* err, size_t errlen);
  catsim_step_fn pre_step;
  catsim_step_fn step;
  catsim_step_fn post_step;
  int (*reset)(void* self, char* err, size_t errlen);
  int (*shutdown)(void* self, char* err, size_t errlen);
  void (*destroy)(void* self);
} catsim_plugin_api_t;

typedef const catsim_plugin_api_t* (*catsim_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif
#endif
