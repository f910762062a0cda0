// catsim._catsim: the kernel's embedding face (catsim::Host) for Python, the SDK's message
// types, and the bridge the `python` plugin drives Python controllers through. The package's
// Python files (catsim/__init__.py, msg.py, gym.py) stand on it.
#include "channels.hpp"
#include "codec.hpp"
#include "plugin_bridge.hpp"

#include <catsim/python/bridge.h>
#include <catsim/host.hpp>
#include <catsim/msg/number_at.hpp>
#include <catsim/msg/types.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace catsim::python {

namespace {

/// a value of a scenario arg as the command line would write it
std::string argText(py::handle v) {
  if (PyBool_Check(v.ptr())) return v.ptr() == Py_True ? "true" : "false";
  if (PyUnicode_Check(v.ptr())) return py::str(v);
  if (PyFloat_Check(v.ptr())) return py::str(py::repr(v));
  if (PyLong_Check(v.ptr())) return py::str(v);
  if (PySequence_Check(v.ptr())) {
    std::string out;
    for (auto item : py::reinterpret_borrow<py::sequence>(v)) out += (out.empty() ? "" : " ") + argText(item);
    return out;
  }
  throw py::type_error("args: expected str, int, float, bool or a list of them, got " +
                       std::string(py::str(py::type::handle_of(v).attr("__name__"))));
}

const char* reasonName(EndReason r) {
  switch (r) {
    case EndReason::kRunning:
      return "running";
    case EndReason::kDuration:
      return "duration";
    case EndReason::kRequested:
      return "requested";
    case EndReason::kStopped:
      return "stopped";
    case EndReason::kPluginError:
      return "plugin_error";
  }
  return "running";
}

using msg::NumberAt;

NumberAt numberAt(const msg::TypeInfo& type, const std::string& field, const std::string& who) {
  std::string why;
  auto at = msg::numberAt(type, field, &why, who == "field_writer");
  if (!at) raise(who + ": " + why);
  return *at;
}

/// the newest value of one numeric field on many channels of one type, as a numpy array, in
/// one call (an env's speeds and gaps: no message objects made); or how many messages came
class FieldReader {
 public:
  FieldReader(std::vector<sdk::RawSubscriber> subs, const msg::TypeInfo& type, const std::string& field, bool count,
              double missing, Alive alive)
      : subs_(std::move(subs)), count_(count), last_(subs_.size(), missing), alive_(std::move(alive)) {
    if (!count_) at_ = numberAt(type, field, "field_reader");
  }

  py::array_t<double> read() {
    if (!*alive_) raise("field_reader: its host has shut down");
    {
      py::gil_scoped_release release;
      drain();
    }
    return values();
  }

  /// takes what arrived (no Python: any thread, the GIL released)
  void drain() {
    for (size_t i = 0; i < subs_.size(); ++i) {
      if (count_) {
        double n = 0;
        while (auto r = subs_[i].take()) n += 1;
        last_[i] = n;
        continue;
      }
      sdk::RawReceived newest;
      while (auto r = subs_[i].take()) newest = std::move(r);
      if (newest) last_[i] = at_.get(static_cast<const char*>(newest.data()));
    }
  }

  /// the values as the last drain left them
  py::array_t<double> values() const {
    py::array_t<double> out(static_cast<ssize_t>(last_.size()));
    std::memcpy(out.mutable_data(), last_.data(), last_.size() * sizeof(double));
    return out;
  }
  [[nodiscard]] bool alive() const { return *alive_; }

 private:
  std::vector<sdk::RawSubscriber> subs_;
  bool count_;
  std::vector<double> last_;
  Alive alive_;
  NumberAt at_;
};

/// a message of one type published with one numeric field set from a float, without making
/// a message each time (an env's command): the rest of the message is the template's
class FieldWriter {
 public:
  FieldWriter(sdk::RawPublisher pub, std::string chunk, const msg::TypeInfo& type, const std::string& field,
              Alive alive)
      : pub_(std::move(pub)),
        chunk_(std::move(chunk)),
        at_(numberAt(type, field, "field_writer")),
        alive_(std::move(alive)) {}
  void set(double v) { value_ = v; }
  /// publishes the template with the field at the value set (no Python: any thread)
  void publish() {
    at_.put(chunk_.data(), value_);
    auto loan = pub_.loan(chunk_.size());
    std::memcpy(loan.data(), chunk_.data(), chunk_.size());
    pub_.publish(std::move(loan), chunk_.size());
  }
  void write(double v) {
    if (!*alive_) raise("field_writer: its host has shut down");
    set(v);
    publish();
  }

 private:
  sdk::RawPublisher pub_;
  std::string chunk_;
  NumberAt at_;
  Alive alive_;
  double value_{0};
};

class PyHost {
 public:
  PyHost(const std::string& scenario, const py::object& args, const py::object& seed, const py::object& threads,
         const py::object& duration, const py::object& rtf, bool broker, bool quiet, const py::object& record) {
    HostOptions o;
    if (!args.is_none()) {
      if (!PyDict_Check(args.ptr())) throw py::type_error("args: expected a dict of name to value");
      for (auto [k, v] : py::reinterpret_borrow<py::dict>(args)) {
        if (!PyUnicode_Check(k.ptr())) throw py::type_error("args: names are str");
        o.args[py::str(k)] = argText(v);
      }
    }
    if (!seed.is_none()) {
      auto s = seed.cast<long long>();
      if (s < 0) throw py::value_error("seed: not negative");
      o.seed = static_cast<uint64_t>(s);
    }
    if (!threads.is_none()) o.threads = threads.cast<int>();
    if (!duration.is_none()) o.duration = duration.cast<double>();
    if (!rtf.is_none()) o.rtf = rtf.cast<double>();
    if (!record.is_none()) o.keys["record"] = {{"file", py::str(record)}};
    o.broker = broker;
    o.quiet = quiet;
    py::gil_scoped_release release;  // a Python controller of the scenario configures on this thread
    host_ = std::make_unique<Host>(scenario, o);
  }
  ~PyHost() {
    if (!host_) return;
    try {
      close();
    } catch (...) {
      // a destructor says nothing: close() or the context manager reports
    }
  }

  void step(uint64_t n) {
    live();
    if (n <= 1000) {
      py::gil_scoped_release release;
      host_->step(n);
      return;
    }
    uint64_t done = 0;
    runSliced([&] { return ++done >= n; });
  }

  std::string run() {
    live();
    runSliced([] { return false; });
    return reasonName(host_->endReason());
  }

  void close() {
    if (!host_) return;
    *alive_ = false;
    std::unique_ptr<Host> h = std::move(host_);
    py::gil_scoped_release release;
    h->shutdown();
  }

  Subscriber subscribe(const std::string& topic) {
    live();
    const msg::TypeInfo* t = channelType(topic);
    if (!t) raise("subscribe(" + topic + "): no plugin of this run publishes it (host.topics() lists the channels)");
    return Subscriber(host_->subscribeRaw(topic, *t), topic, *t, alive_);
  }

  Publisher advertise(const std::string& topic, const py::object& type) {
    live();
    const msg::TypeInfo* t = type.is_none() ? channelType(topic) : &typeFrom(type);
    if (!t)
      raise("advertise(" + topic + "): no plugin of this run subscribes to it (host.topics() lists the channels)");
    return Publisher(host_->advertiseRaw(topic, *t), topic, *t, alive_);
  }

  FieldReader fieldReader(const std::vector<std::string>& topics, const std::string& field, bool count,
                          double missing) {
    live();
    if (topics.empty()) raise("field_reader: no topics");
    const msg::TypeInfo* type = nullptr;
    std::vector<sdk::RawSubscriber> subs;
    for (auto& topic : topics) {
      const msg::TypeInfo* t = channelType(topic);
      if (!t) raise("field_reader(" + topic + "): no plugin of this run publishes it");
      if (type && t != type)
        raise("field_reader(" + topic + "): " + t->name + ", not " + type->name + " as " + topics[0]);
      type = t;
      subs.push_back(host_->subscribeRaw(topic, *t));
    }
    return FieldReader(std::move(subs), *type, field, count, missing, alive_);
  }

  FieldWriter fieldWriter(const std::string& topic, py::handle message, const std::string& field) {
    live();
    const msg::TypeInfo& t = typeFrom(py::type::handle_of(message));
    Encoder enc(t, message, "field_writer(" + topic + ")");
    std::string chunk(enc.size(), '\0');
    enc.write(chunk.data());
    return FieldWriter(host_->advertiseRaw(topic, t), std::move(chunk), t, field, alive_);
  }

  py::list topics() const {
    live();
    py::list out;
    for (auto& t : host_->topics()) {
      py::dict d;
      d["name"] = t.name;
      d["type"] = t.type;
      d["publishers"] = t.publishers;
      d["subscribers"] = t.subscribers;
      out.append(d);
    }
    return out;
  }

  [[nodiscard]] Host& host() const {
    live();
    return *host_;
  }
  [[nodiscard]] bool closed() const { return !host_; }

 private:
  void live() const {
    if (!host_) raise("the host has shut down (close() or the end of its with block)");
  }

  /// runs until done() or the end, with Ctrl-C heard every 1000 ticks (Python's handler runs)
  template <class Done>
  void runSliced(Done&& done) {
    bool interrupted = false;
    uint64_t ticks = 0;
    {
      py::gil_scoped_release release;
      host_->runUntil([&] {
        if (done()) return true;
        if (++ticks % 1000) return false;
        py::gil_scoped_acquire gil;
        interrupted = PyErr_CheckSignals() != 0;
        return interrupted;
      });
    }
    if (interrupted) throw py::error_already_set();
  }

  /// a channel's type (the run's channels are fixed once it is configured: looked up once)
  const msg::TypeInfo* channelType(const std::string& topic) {
    if (types_.empty()) {
      types_["/clock"] = msg::findType("rosgraph_msgs/Clock");
      for (auto& t : host_->topics()) types_[t.name] = msg::findType(t.type);
    }
    auto it = types_.find(topic);
    return it == types_.end() ? nullptr : it->second;
  }

  std::unique_ptr<Host> host_;
  Alive alive_ = std::make_shared<bool>(true);
  std::map<std::string, const msg::TypeInfo*> types_;
};

/// steps several hosts at once, one thread each (the caller's for the first), the GIL released:
/// a VectorEnv's step; the threads stay for the next call
class StepPool {
 public:
  ~StepPool() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : workers_) t.join();
  }
  /// runs every job; the first error is rethrown once all are done
  void run(std::vector<std::function<void()>>& jobs) {
    if (jobs.empty()) return;
    std::vector<std::exception_ptr> errors(jobs.size());
    {
      std::unique_lock<std::mutex> lock(m_);
      while (workers_.size() + 1 < jobs.size()) workers_.emplace_back([this, k = workers_.size()] { work(k + 1); });
      jobs_ = &jobs;
      errors_ = &errors;
      left_ = jobs.size() - 1;
      ++generation_;
    }
    cv_.notify_all();
    try {
      jobs[0]();
    } catch (...) {
      errors[0] = std::current_exception();
    }
    {
      std::unique_lock<std::mutex> lock(m_);
      done_.wait(lock, [&] { return left_ == 0; });
      jobs_ = nullptr;
    }
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }

 private:
  void work(size_t k) {
    uint64_t seen = 0;
    for (;;) {
      std::function<void()>* job = nullptr;
      std::exception_ptr* error = nullptr;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return stop_ || (generation_ != seen && jobs_); });
        if (stop_) return;
        seen = generation_;
        if (k >= jobs_->size()) continue;
        job = &(*jobs_)[k];
        error = &(*errors_)[k];
      }
      try {
        (*job)();
      } catch (...) {
        *error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m_);
      if (--left_ == 0) done_.notify_all();
    }
  }
  std::mutex m_;
  std::condition_variable cv_, done_;
  std::vector<std::thread> workers_;
  std::vector<std::function<void()>>* jobs_{nullptr};
  std::vector<std::exception_ptr>* errors_{nullptr};
  size_t left_{0};
  uint64_t generation_{0};
  bool stop_{false};
};

py::list typeTable() {
  py::list out;
  for (const msg::TypeInfo* t : msg::allTypes()) {
    py::list fields;
    for (const msg::Field& f : t->fields)
      fields.append(py::make_tuple(f.name, static_cast<int>(f.kind), f.fixed_count, f.var_array,
                                   f.string_capacity ? f.string_capacity - 1 : 0,
                                   f.kind == msg::Kind::kStruct ? py::object(py::str(f.nested()->name)) : py::none()));
    out.append(py::make_tuple(t->name, t->md5, t->definition, fields));
  }
  return out;
}

}  // namespace

}  // namespace catsim::python

PYBIND11_MODULE(_catsim, m) {
  namespace py = pybind11;
  using namespace catsim::python;
  m.doc() = "catsim's kernel and messages (use the catsim package: import catsim)";
  m.add_object("Error", errorType());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const catsim::Error& e) {
      PyErr_SetString(errorType().ptr(), e.what());
    }
  });

  m.def("_types", &typeTable, "every SDK message type: (name, md5, definition, fields)");
  m.def("_register_class", &registerClass);
  m.def("_register_time_classes", &registerTimeClasses);
  m.def(
      "_decode",
      [](py::handle type, py::bytes chunk) {
        std::string s = chunk;
        return decode(typeFrom(type), s.data(), s.size());
      },
      "a message from its chunk layout (for tests)");
  m.def(
      "_encode",
      [](py::handle message) {
        const auto& t = typeFrom(py::type::handle_of(message));
        Encoder enc(t, message, "encode");
        std::string out(enc.size(), '\0');
        enc.write(out.data());
        return py::bytes(out);
      },
      "a message in chunk layout (for tests)");

  py::class_<Subscriber>(m, "Subscriber",
                         "A channel's messages: latest(), or iterate what arrived since the last look.")
      .def("latest", &Subscriber::latest, "the newest message that has arrived so far (None before the first)")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__",
           [](Subscriber& s) {
             py::object o = s.next();
             if (o.is_none()) throw py::stop_iteration();
             return o;
           })
      .def_property_readonly("latest_time", &Subscriber::latestTime,
                             "sim time the newest message looked at was published, s")
      .def_property_readonly("topic", &Subscriber::topic)
      .def_property_readonly("type", [](const Subscriber& s) { return std::string(s.type().name); });

  py::class_<Publisher>(m, "Publisher", "Publishes messages of one type on one channel.")
      .def("publish", &Publisher::publish, py::arg("message"), "copies the message into shared memory and publishes it")
      .def_property_readonly("has_subscribers", &Publisher::hasSubscribers)
      .def_property_readonly("topic", &Publisher::topic)
      .def_property_readonly("type", [](const Publisher& p) { return std::string(p.type().name); });

  py::class_<FieldReader>(m, "FieldReader", "The newest value of one number on many channels, as a numpy array.")
      .def("values", &FieldReader::values, "the values as the last read (or _vector_step) left them")
      .def("read", &FieldReader::read,
           "one value a channel (the last one known; `missing` before the first), or with count=True the messages "
           "that arrived since the last read");

  py::class_<FieldWriter>(m, "FieldWriter", "A message published with one float field set, no message made.")
      .def("write", &FieldWriter::write, py::arg("value"), "publishes the template with the field at `value`")
      .def("set", &FieldWriter::set, py::arg("value"), "the value the next publish (a _vector_step) sends");
  py::class_<PyHost>(m, "Host", R"(A run of one scenario in this process: the run catsim-host makes.

    with catsim.Host("configs/paper_velocity_control.yaml", args={"r": 3.0}) as host:
        vel = host.subscribe("/ego/vel")
        while not host.ended:
            host.step()
            m = vel.latest()
)")
      .def(py::init<const std::string&, const py::object&, const py::object&, const py::object&, const py::object&,
                    const py::object&, bool, bool, const py::object&>(),
           py::arg("scenario"), py::arg("args") = py::none(), py::arg("seed") = py::none(),
           py::arg("threads") = py::none(), py::kw_only(), py::arg("duration") = py::none(),
           py::arg("rtf") = py::none(), py::arg("broker") = true, py::arg("quiet") = false,
           py::arg("record") = py::none(),
           "loads and starts a scenario (args: its name:=value args); broker=False: no tool can attach, "
           "several hosts may run in one process")
      .def("step", &PyHost::step, py::arg("n") = 1, "runs n ticks (fewer when the run ends)")
      .def("run", &PyHost::run, "runs to the end; returns why it ended")
      .def("close", &PyHost::close, "every plugin's shutdown (outputs written); once")
      .def("subscribe", &PyHost::subscribe, py::arg("topic"), "a subscriber to a channel a plugin of the run publishes")
      .def("advertise", &PyHost::advertise, py::arg("topic"), py::arg("type") = py::none(),
           "a publisher onto a channel a plugin of the run subscribes to")
      .def("topics", &PyHost::topics, "every channel of the run")
      .def("field_writer", &PyHost::fieldWriter, py::arg("topic"), py::arg("message"), py::arg("field"),
           "a writer onto a channel plugins subscribe to: `message` with its float field `field` set by .write(v)")
      .def("field_reader", &PyHost::fieldReader, py::arg("topics"), py::arg("field") = "", py::kw_only(),
           py::arg("count") = false, py::arg("missing") = std::nan(""),
           "a reader of one numeric field (\"linear.x\") of many channels of one type: .read() gives the newest "
           "value of each as a float64 array without making messages (count=True: how many arrived)")
      .def(
          "stop", [](PyHost& h) { h.host().stop(); }, "the run ends after the current tick")
      .def_property_readonly(
          "time", [](const PyHost& h) { return h.host().time(); }, "sim time reached, s")
      .def_property_readonly("ticks", [](const PyHost& h) { return h.host().ticks(); })
      .def_property_readonly(
          "step_length", [](const PyHost& h) { return static_cast<double>(h.host().stepNs()) * 1e-9; },
          "the base tick, s")
      .def_property_readonly("ended", [](const PyHost& h) { return h.closed() || h.host().ended(); })
      .def_property_readonly("end_reason",
                             [](const PyHost& h) { return std::string(reasonName(h.host().endReason())); })
      .def_property_readonly("end_message", [](const PyHost& h) { return h.host().endMessage(); })
      .def_property_readonly(
          "args", [](const PyHost& h) { return h.host().args(); }, "the scenario's resolved args")
      .def_property(
          "paused", [](const PyHost& h) { return h.host().paused(); }, [](PyHost& h, bool p) { h.host().setPaused(p); })
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](PyHost& h, py::handle, py::handle, py::handle) {
        h.close();
        return false;
      });

  m.def(
      "_vector_step",
      [](const std::vector<PyHost*>& hosts, const std::vector<uint64_t>& ticks,
         const std::vector<FieldWriter*>& writers, const std::vector<std::vector<FieldReader*>>& readers) {
        static auto* pool = new StepPool();  // its threads live as long as the process
        if (ticks.size() != hosts.size() || writers.size() != hosts.size() || readers.size() != hosts.size())
          throw py::value_error("_vector_step: one tick count, writer and reader list a host");
        std::vector<std::function<void()>> jobs;
        for (size_t i = 0; i < hosts.size(); ++i)
          jobs.emplace_back([h = &hosts[i]->host(), n = ticks[i], w = writers[i], rs = readers[i]] {
            if (w) w->publish();  // None: no command
            h->step(n);
            for (FieldReader* r : rs) r->drain();
          });
        py::gil_scoped_release release;
        pool->run(jobs);
      },
      "for every env at once (one thread each, no GIL): its writer publishes, its host steps, its readers drain");

  bindPlugin(m);
  m.add_object("_plugin_bridge", py::capsule(pluginBridge(), CATSIM_PYTHON_BRIDGE_CAPSULE));
}
