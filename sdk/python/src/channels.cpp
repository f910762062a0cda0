#include "channels.hpp"

#include <cstring>

namespace catsim::python {

py::handle errorType() {
  static PyObject* e = PyErr_NewExceptionWithDoc(
      "catsim.Error", "one line naming the file, line and field where there is one", PyExc_RuntimeError, nullptr);
  return e;
}

void raise(const std::string& line) {
  PyErr_SetString(errorType().ptr(), line.c_str());
  throw py::error_already_set();
}

void Subscriber::check() const {
  if (!*alive_) raise("subscriber of " + topic_ + ": its host has shut down");
}

py::object Subscriber::latest() {
  check();
  sdk::RawReceived newest;
  while (auto r = sub_.take()) newest = std::move(r);
  if (newest) {
    last_ = decode(type_, newest.data(), newest.info().size);
    last_ns_ = newest.info().sim_time_ns;
  }
  return last_;
}

py::object Subscriber::next() {
  check();
  auto r = sub_.take();
  if (!r) return py::none();
  last_ = decode(type_, r.data(), r.info().size);
  last_ns_ = r.info().sim_time_ns;
  return last_;
}

py::object Subscriber::latestTime() const {
  if (last_ns_ < 0) return py::none();
  return py::float_(static_cast<double>(last_ns_) * 1e-9);
}

void Publisher::check() const {
  if (!*alive_) raise("publisher of " + topic_ + ": its host has shut down");
}

void Publisher::publish(py::handle message) {
  check();
  Encoder enc(type_, message, "publish(" + topic_ + ")");
  auto loan = [&] {
    try {
      return pub_.loan(enc.size());
    } catch (const Error& e) {
      raise(e.what());
    }
  }();
  std::memset(loan.data(), 0, enc.size());
  enc.write(loan.data());
  pub_.publish(std::move(loan), enc.size());
}

bool Publisher::hasSubscribers() const {
  check();
  return pub_.hasSubscribers();
}

}  // namespace catsim::python
