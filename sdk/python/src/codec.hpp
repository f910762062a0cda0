// Messages between chunk layout and Python objects, walked from the SDK's type descriptors
// (catsim/msg/core.hpp): one generic codec for every type, as the YAML printer and the ROS
// serialiser are.
//
// A received message is one copy of its chunk (a bytearray the message keeps); its arrays of
// numbers are numpy views into that copy (no second copy); strings, arrays of strings, of times
// and of messages are Python values and lists (copies).
#pragma once

#include <catsim/msg/core.hpp>

#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

namespace catsim::python {

namespace py = pybind11;

/// the Python class of each SDK type; catsim.msg registers them as it builds them
void registerClass(const std::string& type, py::object cls);
void registerTimeClasses(py::object time_cls, py::object duration_cls);
/// the class of a type (throws when catsim.msg has not made it)
py::object classOf(const msg::TypeInfo& t);
/// a type from a message class or a ROS type name; throws TypeError naming what it got
const msg::TypeInfo& typeFrom(py::handle cls_or_name);

/// the message in `size` bytes of chunk layout, as a Python object of its class
py::object decode(const msg::TypeInfo& t, const void* chunk, size_t size);

/// `obj` (an instance of the type's class) in chunk layout: the bytes a loan needs, then the
/// message written into `dst` (at least that many bytes, zeroed); TypeError / ValueError
/// naming the field on a value that does not fit
class Encoder {
 public:
  Encoder(const msg::TypeInfo& t, py::handle obj, std::string where);
  [[nodiscard]] size_t size() const { return size_; }
  void write(void* dst) const;

 private:
  const msg::TypeInfo& t_;
  py::handle obj_;
  std::string where_;
  size_t size_{0};
};

}  // namespace catsim::python
