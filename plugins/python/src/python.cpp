// python: a controller written in Python, as a plugin. The host may be a Python process (a
// catsim.Host) or not (catsim-host): the interpreter is joined or started here, through its C
// entry points found at run time (never linked: a Python process has its own copy of them),
// and everything else happens in the package's extension (catsim._catsim), whose bridge table
// this plugin takes from a capsule.
#include <catsim/abi.h>
#include <catsim/python/bridge.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>

namespace {

namespace fs = std::filesystem;

void copyErr(char* err, size_t n, const std::string& s) {
  if (err && n) std::snprintf(err, n, "%s", s.c_str());
}

/// the few C entry points of libpython this plugin calls
struct Interpreter {
  int (*isInitialized)() = nullptr;
  void (*initializeEx)(int) = nullptr;
  int (*ensure)() = nullptr;  // PyGILState_Ensure (its enum is an int)
  void (*release)(int) = nullptr;
  void* (*saveThread)() = nullptr;
  void* (*capsuleImport)(const char*, int) = nullptr;
  void (*errFetch)(void**, void**, void**) = nullptr;
  void* (*objectStr)(void*) = nullptr;
  const char* (*asUtf8)(void*) = nullptr;
  void (*decRef)(void*) = nullptr;
  void* (*sysGet)(const char*) = nullptr;
  int (*listInsert)(void*, long, void*) = nullptr;
  void* (*fromString)(const char*) = nullptr;

  const catsim_python_bridge_t* bridge = nullptr;
  std::string failure;
};

template <class F>
bool find(void* lib, const char* name, F& out) {
  out = reinterpret_cast<F>(::dlsym(lib, name));
  return out != nullptr;
}

/// the folder of the package catsim that belongs to this plugin: the build tree's
/// build/python, or the installed <libdir>/python3/dist-packages
std::string packageDir() {
  Dl_info info{};
  if (!::dladdr(reinterpret_cast<void*>(&packageDir), &info) || !info.dli_fname) return {};
  fs::path here = fs::path(info.dli_fname).parent_path();  // .../plugins/python
  for (fs::path cand : {here / ".." / ".." / "python", here / ".." / ".." / ".." / "python3" / "dist-packages"}) {
    std::error_code ec;
    if (fs::exists(cand / "catsim" / "__init__.py", ec)) return fs::weakly_canonical(cand, ec).string();
  }
  return {};
}

/// the pending Python exception as one line (the GIL held)
std::string pyError(const Interpreter& py) {
  void *type = nullptr, *value = nullptr, *tb = nullptr;
  py.errFetch(&type, &value, &tb);
  std::string out = "unknown error";
  if (value) {
    if (void* s = py.objectStr(value)) {
      if (const char* c = py.asUtf8(s)) out = c;
      py.decRef(s);
    }
  }
  for (void* o : {type, value, tb})
    if (o) py.decRef(o);
  for (char& c : out)
    if (c == '\n') c = ' ';
  return out;
}

Interpreter& interpreter() {
  static Interpreter py;
  static std::once_flag once;
  std::call_once(once, [] {
    void* lib = RTLD_DEFAULT;
    if (!::dlsym(RTLD_DEFAULT, "Py_IsInitialized")) {
      // not a Python process: start Debian's interpreter
      lib = ::dlopen(CATSIM_LIBPYTHON, RTLD_NOW | RTLD_GLOBAL);
      if (!lib) {
        const char* why = ::dlerror();
        py.failure = std::string("cannot load ") + CATSIM_LIBPYTHON + ": " + (why ? why : "?") +
                     " (Debian: apt-get install libpython3-dev)";
        return;
      }
    }
    bool ok = find(lib, "Py_IsInitialized", py.isInitialized) && find(lib, "Py_InitializeEx", py.initializeEx) &&
              find(lib, "PyGILState_Ensure", py.ensure) && find(lib, "PyGILState_Release", py.release) &&
              find(lib, "PyEval_SaveThread", py.saveThread) && find(lib, "PyCapsule_Import", py.capsuleImport) &&
              find(lib, "PyErr_Fetch", py.errFetch) && find(lib, "PyObject_Str", py.objectStr) &&
              find(lib, "PyUnicode_AsUTF8", py.asUtf8) && find(lib, "Py_DecRef", py.decRef) &&
              find(lib, "PySys_GetObject", py.sysGet) && find(lib, "PyList_Insert", py.listInsert) &&
              find(lib, "PyUnicode_FromString", py.fromString);
    if (!ok) {
      py.failure = "the Python library lacks its C entry points";
      return;
    }
    bool started = false;
    int gil = 0;
    if (!py.isInitialized()) {
      py.initializeEx(0);  // no signal handlers: the host has its own
      started = true;
    } else {
      gil = py.ensure();
    }
    // the package beside this plugin comes first (a host started from the build tree uses the
    // build tree's package); a Python process has catsim imported already
    if (std::string dir = packageDir(); started && !dir.empty())
      if (void* path = py.sysGet("path"))
        if (void* s = py.fromString(dir.c_str())) {
          py.listInsert(path, 0, s);
          py.decRef(s);
        }
    py.bridge = static_cast<const catsim_python_bridge_t*>(py.capsuleImport(CATSIM_PYTHON_BRIDGE_CAPSULE, 0));
    if (!py.bridge)
      py.failure = "cannot import the catsim package (" + pyError(py) +
                   "; build it, or set PYTHONPATH to the folder holding catsim/)";
    else if (py.bridge->struct_size < sizeof(catsim_python_bridge_t) ||
             py.bridge->version != CATSIM_PYTHON_BRIDGE_VERSION) {
      py.failure = "the catsim package found is of another version than this plugin";
      py.bridge = nullptr;
    }
    if (started)
      py.saveThread();  // every call from now on takes the GIL itself, on whatever thread
    else
      py.release(gil);
  });
  return py;
}

struct Instance {
  const catsim_host_api_t* host;
  void* ctx;
  void* self{nullptr};
};

void* create(const catsim_host_api_t* host, void* ctx, char*, size_t) {
  return new Instance{host, ctx};
}

int configure(void* self, char* err, size_t n) {
  auto* in = static_cast<Instance*>(self);
  Interpreter& py = interpreter();
  if (!py.bridge) {
    copyErr(err, n, "python: " + py.failure);
    return 1;
  }
  in->self = py.bridge->create(in->host, in->ctx, err, n);
  return in->self ? 0 : 1;
}

int preStep(void* self, const catsim_step_info_t* info, char* err, size_t n) {
  auto* in = static_cast<Instance*>(self);
  return interpreter().bridge->step(in->self, info, err, n);
}

int shutdown(void* self, char* err, size_t n) {
  auto* in = static_cast<Instance*>(self);
  if (!in->self) return 0;
  return interpreter().bridge->shutdown(in->self, err, n);
}

int reset(void*, char*, size_t) {
  return 0;
}

void destroy(void* self) {
  auto* in = static_cast<Instance*>(self);
  if (in->self) interpreter().bridge->destroy(in->self);
  delete in;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const catsim_plugin_api_t* catsim_plugin_entry(void) {
  static const catsim_plugin_api_t table{sizeof(catsim_plugin_api_t),
                                         CATSIM_API_VERSION,
                                         "python",
                                         CATSIM_HOOK_CONFIGURE | CATSIM_HOOK_PRE_STEP | CATSIM_HOOK_SHUTDOWN,
                                         &create,
                                         &configure,
                                         &preStep,
                                         nullptr,
                                         nullptr,
                                         &reset,
                                         &shutdown,
                                         &destroy};
  return &table;
}
