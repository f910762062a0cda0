// CATSIM_PLUGIN(Class): exports the C-ABI entry table for a plugin class.
#pragma once

#include <catsim/abi.h>
#include <catsim/step_info.hpp>

#include <cstdio>
#include <exception>
#include <utility>

namespace catsim::sdk {
class Context;

namespace detail {

inline void copyError(char* err, size_t errlen, const char* what) {
  if (err && errlen) std::snprintf(err, errlen, "%s", what);
}

/// runs f, turning any exception into a non-zero return with its message in err
template <class F>
int guarded(char* err, size_t errlen, F&& f) {
  try {
    std::forward<F>(f)();
    return 0;
  } catch (const std::exception& e) {
    copyError(err, errlen, e.what());
  } catch (...) {
    copyError(err, errlen, "unknown exception");
  }
  return 1;
}

/// one plugin instance: the user's object and its context
template <class C, class Ctx>
struct Instance {
  Ctx ctx;
  C object;
  Instance(const catsim_host_api_t* h, void* c) : ctx(h, c), object() {}
};

template <class C, class Ctx>
struct Table {
  using I = Instance<C, Ctx>;
  static constexpr bool kConfigure = requires(C & c, Ctx& x) { c.configure(x); };
  static constexpr bool kPre = requires(C & c, const StepInfo& i) { c.preStep(i); };
  static constexpr bool kStep = requires(C & c, const StepInfo& i) { c.step(i); };
  static constexpr bool kPost = requires(C & c, const StepInfo& i) { c.postStep(i); };
  static constexpr bool kReset = requires(C & c) { c.reset(); };
  static constexpr bool kShutdown = requires(C & c) { c.shutdown(); };

  static void* create(const catsim_host_api_t* h, void* ctx, char* err, size_t errlen) {
    I* out = nullptr;
    guarded(err, errlen, [&] { out = new I(h, ctx); });
    return out;
  }
  static int configure(void* self, char* err, size_t errlen) {
    return guarded(err, errlen, [&] {
      auto* i = static_cast<I*>(self);
      if constexpr (kConfigure) i->object.configure(i->ctx);
    });
  }
  template <int kPhase>
  static int stepHook(void* self, const catsim_step_info_t* info, char* err, size_t errlen) {
    return guarded(err, errlen, [&] {
      auto& o = static_cast<I*>(self)->object;
      StepInfo s = StepInfo::from(*info);
      if constexpr (kPhase == 0 && kPre) o.preStep(s);
      if constexpr (kPhase == 1 && kStep) o.step(s);
      if constexpr (kPhase == 2 && kPost) o.postStep(s);
    });
  }
  static int reset(void* self, char* err, size_t errlen) {
    return guarded(err, errlen, [&] {
      if constexpr (kReset) static_cast<I*>(self)->object.reset();
    });
  }
  static int shutdown(void* self, char* err, size_t errlen) {
    return guarded(err, errlen, [&] {
      if constexpr (kShutdown) static_cast<I*>(self)->object.shutdown();
    });
  }
  static void destroy(void* self) { delete static_cast<I*>(self); }

  static const catsim_plugin_api_t* get(const char* class_name) {
    static const catsim_plugin_api_t table{
        sizeof(catsim_plugin_api_t),
        CATSIM_API_VERSION,
        class_name,
        (kConfigure ? uint32_t{CATSIM_HOOK_CONFIGURE} : 0u) | (kPre ? uint32_t{CATSIM_HOOK_PRE_STEP} : 0u) |
            (kStep ? uint32_t{CATSIM_HOOK_STEP} : 0u) | (kPost ? uint32_t{CATSIM_HOOK_POST_STEP} : 0u) |
            (kReset ? uint32_t{CATSIM_HOOK_RESET} : 0u) | (kShutdown ? uint32_t{CATSIM_HOOK_SHUTDOWN} : 0u),
        &create,
        &configure,
        kPre ? &stepHook<0> : nullptr,
        kStep ? &stepHook<1> : nullptr,
        kPost ? &stepHook<2> : nullptr,
        &reset,
        &shutdown,
        &destroy,
    };
    return &table;
  }
};
}  // namespace detail
}  // namespace catsim::sdk

#if defined(_WIN32)
#define CATSIM_EXPORT_ __declspec(dllexport)
#else
#define CATSIM_EXPORT_ __attribute__((visibility("default")))
#endif

/// Registers `Class` as this library's plugin. Use once per library, at
/// namespace scope, after the class definition (and include catsim/plugin.hpp).
#define CATSIM_PLUGIN(Class)                                                         \
  extern "C" CATSIM_EXPORT_ const catsim_plugin_api_t* catsim_plugin_entry(void) {   \
    return ::catsim::sdk::detail::Table<Class, ::catsim::sdk::Context>::get(#Class); \
  }
