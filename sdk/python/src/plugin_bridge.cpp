// The Python side of the `python` plugin (plugins/python): an instance's module imported, its
// class made and driven, each call under the GIL; what the class sees is a PluginContext.
#include "plugin_bridge.hpp"

#include <catsim/python/bridge.h>
#include <catsim/msg/types.hpp>
#include <catsim/strings.hpp>

#include <cstdio>
#include <cstring>

namespace catsim::python {

namespace {

void copyErr(char* err, size_t n, const std::string& s) {
  if (err && n) std::snprintf(err, n, "%s", s.c_str());
}

/// one line for a Python exception: the innermost frame of the plugin's own code, the
/// exception's type and words (catsim._plugin.error_line)
std::string lineOf(py::error_already_set& e, const std::string& what) {
  try {
    return py::str(py::module_::import("catsim._plugin").attr("error_line")(e.value(), what, e.trace()));
  } catch (py::error_already_set& again) {
    return what + ": " + e.what();
  }
}

struct Instance {
  py::object ctx_obj;
  PluginContext* ctx{nullptr};
  py::object object;
  py::object step, shutdown;
  std::string class_name;
};

void* create(const catsim_host_api_t* host, void* ctx, char* err, size_t n) {
  py::gil_scoped_acquire gil;
  std::string cls = "class";
  try {
    auto text = [&](const char* name) {
      const char* v = nullptr;
      if (host->param(ctx, name, CATSIM_PARAM_STRING, &v) != 0 || !v)
        raise(std::string("parameter ") + name + " is missing");
      return std::string(v);
    };
    std::string module = text("module");
    cls = text("class");
    py::object klass = py::module_::import("catsim._plugin").attr("load_class")(module, cls);
    auto inst = std::make_unique<Instance>();
    inst->class_name = cls;
    inst->ctx_obj = py::cast(PluginContext(host, ctx), py::return_value_policy::move);
    inst->ctx = inst->ctx_obj.cast<PluginContext*>();
    try {
      inst->object = klass();
    } catch (py::error_already_set& e) {
      copyErr(err, n, lineOf(e, cls + "()"));
      return nullptr;
    }
    inst->step = inst->object.attr("step");
    if (py::hasattr(inst->object, "shutdown")) inst->shutdown = inst->object.attr("shutdown");
    if (py::hasattr(inst->object, "configure")) {
      try {
        inst->object.attr("configure")(inst->ctx_obj);
      } catch (py::error_already_set& e) {
        copyErr(err, n, lineOf(e, cls + ".configure"));
        return nullptr;
      }
    }
    inst->ctx->configured();
    return inst.release();
  } catch (py::error_already_set& e) {
    copyErr(err, n, lineOf(e, "python"));
  } catch (const std::exception& e) {
    copyErr(err, n, e.what());
  }
  return nullptr;
}

int step(void* self, const catsim_step_info_t* info, char* err, size_t n) {
  auto* inst = static_cast<Instance*>(self);
  py::gil_scoped_acquire gil;
  inst->ctx->setStep(*info);
  PyObject* r = PyObject_CallOneArg(inst->step.ptr(), inst->ctx_obj.ptr());
  if (r) {
    Py_DECREF(r);
    return 0;
  }
  py::error_already_set e;
  copyErr(err, n, lineOf(e, inst->class_name + ".step"));
  return 1;
}

int shutdown(void* self, char* err, size_t n) {
  auto* inst = static_cast<Instance*>(self);
  py::gil_scoped_acquire gil;
  int rc = 0;
  if (inst->shutdown) try {
      inst->shutdown(inst->ctx_obj);
    } catch (py::error_already_set& e) {
      copyErr(err, n, lineOf(e, inst->class_name + ".shutdown"));
      rc = 1;
    }
  inst->ctx->closed();
  return rc;
}

void destroy(void* self) {
  auto* inst = static_cast<Instance*>(self);
  py::gil_scoped_acquire gil;
  if (inst->ctx) inst->ctx->closed();
  delete inst;
}

const catsim_python_bridge_t kBridge{
    sizeof(catsim_python_bridge_t), CATSIM_PYTHON_BRIDGE_VERSION, &create, &step, &shutdown, &destroy};

}  // namespace

PluginContext::PluginContext(const catsim_host_api_t* host, void* ctx)
    : host_(host), ctx_(ctx), alive_(std::make_shared<bool>(true)) {}

py::object PluginContext::param(const std::string& name, py::object fallback) const {
  const char* s = nullptr;
  int rc = host_->param(ctx_, name.c_str(), CATSIM_PARAM_STRING, &s);
  if (rc == 1) {
    if (fallback.is_none())
      raise("param(" + name + "): the scenario sets no parameter '" + name + "' and no default was given");
    return fallback;
  }
  if (rc == 0) {
    std::string text = s ? s : "";
    auto bad = [&](const char* what) -> py::object { raise("param(" + name + "): '" + text + "' is not " + what); };
    if (fallback.is_none() || PyUnicode_Check(fallback.ptr())) return py::str(text);
    if (PyBool_Check(fallback.ptr())) {
      if (text == "true" || text == "True") return py::bool_(true);
      if (text == "false" || text == "False") return py::bool_(false);
      return bad("true or false");
    }
    if (PyLong_Check(fallback.ptr())) {
      auto v = parseInt(text);
      if (!v) return bad("an integer");
      return py::int_(*v);
    }
    if (PyFloat_Check(fallback.ptr())) {
      auto v = parseDouble(text);
      if (!v) return bad("a number");
      return py::float_(*v);
    }
    return py::str(text);
  }
  // a declared parameter of another type (rate)
  double d = 0;
  if (host_->param(ctx_, name.c_str(), CATSIM_PARAM_DOUBLE, &d) == 0) {
    int64_t i = 0;
    if (host_->param(ctx_, name.c_str(), CATSIM_PARAM_INT, &i) == 0) return py::int_(i);
    return py::float_(d);
  }
  uint8_t b = 0;
  if (host_->param(ctx_, name.c_str(), CATSIM_PARAM_BOOL, &b) == 0) return py::bool_(b != 0);
  raise("param(" + name + "): a parameter of a type Python cannot read");
}

Subscriber PluginContext::subscribe(const std::string& topic, py::handle type) {
  if (configured_) raise("subscribe(" + topic + "): channels are opened in configure(ctx), not later");
  const msg::TypeInfo& t = typeFrom(type);
  char err[CATSIM_ERROR_LENGTH] = {0};
  void* h = host_->subscribe(ctx_, topic.c_str(), t.name, t.md5, err, sizeof err);
  if (!h) raise(err);
  std::string name = host_->resolve(ctx_, topic.c_str());
  return Subscriber(sdk::RawSubscriber(host_, h, &t, name), name, t, alive_);
}

Publisher PluginContext::advertise(const std::string& topic, py::handle type) {
  if (configured_) raise("advertise(" + topic + "): channels are opened in configure(ctx), not later");
  const msg::TypeInfo& t = typeFrom(type);
  char err[CATSIM_ERROR_LENGTH] = {0};
  void* h = host_->advertise(ctx_, topic.c_str(), t.name, t.md5, err, sizeof err);
  if (!h) raise(err);
  std::string name = host_->resolve(ctx_, topic.c_str());
  return Publisher(sdk::RawPublisher(host_, h, &t), name, t, alive_);
}

std::string PluginContext::robot() const {
  return host_->robot(ctx_);
}
std::string PluginContext::name() const {
  return host_->instance_name(ctx_);
}
uint64_t PluginContext::seed() const {
  return host_->seed(ctx_);
}
double PluginContext::stepLength() const {
  return static_cast<double>(host_->step_ns(ctx_)) * 1e-9;
}
std::string PluginContext::resolve(const std::string& topic) const {
  return host_->resolve(ctx_, topic.c_str());
}
void PluginContext::log(int level, const std::string& text) const {
  host_->log(ctx_, level, text.c_str());
}
void PluginContext::requestStop(const std::string& reason) const {
  host_->request_stop(ctx_, reason.c_str());
}

const void* pluginBridge() {
  return &kBridge;
}

void bindPlugin(py::module_& m) {
  py::class_<PluginContext>(m, "PluginContext",
                            "What a Python controller's configure(ctx) and step(ctx) receive (the `python` plugin).")
      .def("param", &PluginContext::param, py::arg("name"), py::arg("default") = py::none(),
           "the scenario's parameter `name`, read as the default's type (str, float, int, bool); the default when "
           "the scenario sets none")
      .def("subscribe", &PluginContext::subscribe, py::arg("topic"), py::arg("type"),
           "a subscriber (in configure): `~/vel` is the instance's robot's; any channel a plugin of the run publishes")
      .def("advertise", &PluginContext::advertise, py::arg("topic"), py::arg("type"), "a publisher (in configure)")
      .def_property_readonly("time", &PluginContext::time, "sim time of this tick, s")
      .def_property_readonly("dt", &PluginContext::dt, "sim time since this instance last ran, s")
      .def_property_readonly("iteration", &PluginContext::iteration, "the host's tick counter, 1 for the first")
      .def_property_readonly("step_length", &PluginContext::stepLength, "the run's base tick, s")
      .def_property_readonly("robot", &PluginContext::robot, "the robot this instance serves (\"\" for none)")
      .def_property_readonly("name", &PluginContext::name, "the instance's name in the scenario")
      .def_property_readonly("seed", &PluginContext::seed, "a seed for this instance (from the run's seed)")
      .def("resolve", &PluginContext::resolve, py::arg("topic"),
           "the channel a topic names (\"~/vel\" -> \"/ego/vel\")")
      .def("info", [](const PluginContext& c, const std::string& s) { c.log(CATSIM_LOG_INFO, s); })
      .def("warn", [](const PluginContext& c, const std::string& s) { c.log(CATSIM_LOG_WARN, s); })
      .def("request_stop", &PluginContext::requestStop, py::arg("reason"), "ends the run cleanly after this tick");
}

}  // namespace catsim::python
