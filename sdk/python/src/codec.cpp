#include "codec.hpp"

#include <catsim/msg/types.hpp>
#include <catsim/msg/walk.hpp>

#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace catsim::python {

namespace {

using msg::Field;
using msg::Kind;
using msg::TypeInfo;

struct ClassEntry {
  py::object cls;
  std::vector<py::object> names;  // interned field names, in the descriptor's order
};

std::unordered_map<const TypeInfo*, ClassEntry>& classes() {
  static auto* m = new std::unordered_map<const TypeInfo*, ClassEntry>();  // lives as long as the interpreter
  return *m;
}
py::object& timeClass() {
  static auto* o = new py::object();
  return *o;
}
py::object& durationClass() {
  static auto* o = new py::object();
  return *o;
}

const ClassEntry& entryOf(const TypeInfo& t) {
  auto it = classes().find(&t);
  if (it == classes().end()) throw py::type_error(std::string("catsim.msg has no class for ") + t.name);
  return it->second;
}

const py::module_& numpyModule() {
  static auto* m = new py::module_(py::module_::import("numpy"));
  return *m;
}

bool numeric(Kind k) {
  return k <= Kind::kFloat64;
}

/// numpy's dtype of a numeric kind
py::dtype dtypeOf(Kind k) {
  switch (k) {
    case Kind::kBool:
      return py::dtype("bool");
    case Kind::kInt8:
      return py::dtype("int8");
    case Kind::kUInt8:
      return py::dtype("uint8");
    case Kind::kInt16:
      return py::dtype("int16");
    case Kind::kUInt16:
      return py::dtype("uint16");
    case Kind::kInt32:
      return py::dtype("int32");
    case Kind::kUInt32:
      return py::dtype("uint32");
    case Kind::kInt64:
      return py::dtype("int64");
    case Kind::kUInt64:
      return py::dtype("uint64");
    case Kind::kFloat32:
      return py::dtype("float32");
    default:
      return py::dtype("float64");
  }
}

template <class T>
T load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

py::object scalar(const Field& f, const char* p, const py::object& owner);

py::object decodeStruct(const TypeInfo& t, const char* base, const py::object& owner) {
  const ClassEntry& e = entryOf(t);
  PyObject* obj =
      reinterpret_cast<PyTypeObject*>(e.cls.ptr())->tp_alloc(reinterpret_cast<PyTypeObject*>(e.cls.ptr()), 0);
  if (!obj) throw py::error_already_set();
  py::object out = py::reinterpret_steal<py::object>(obj);
  for (size_t i = 0; i < t.fields.size(); ++i) {
    const Field& f = t.fields[i];
    msg::FieldElems el = msg::elementsOf(f, base);
    py::object v;
    if (!el.list) {
      v = scalar(f, el.data, owner);
    } else if (numeric(f.kind)) {
      // a view into the message's copy of its chunk
      if (el.count == 0) {
        v = py::array(dtypeOf(f.kind), std::vector<ssize_t>{0});
      } else {
        auto* start = const_cast<char*>(el.data);
        v = py::array(dtypeOf(f.kind), std::vector<ssize_t>{static_cast<ssize_t>(el.count)},
                      std::vector<ssize_t>{static_cast<ssize_t>(f.elem_size)}, start, owner);
      }
    } else {
      py::list l(el.count);
      for (uint32_t k = 0; k < el.count; ++k) l[k] = scalar(f, el.at(k), owner);
      v = std::move(l);
    }
    if (PyObject_SetAttr(obj, e.names[i].ptr(), v.ptr()) != 0) throw py::error_already_set();
  }
  return out;
}

py::object scalar(const Field& f, const char* p, const py::object& owner) {
  switch (f.kind) {
    case Kind::kBool:
      return py::bool_(*p != 0);
    case Kind::kInt8:
      return py::int_(load<int8_t>(p));
    case Kind::kUInt8:
      return py::int_(load<uint8_t>(p));
    case Kind::kInt16:
      return py::int_(load<int16_t>(p));
    case Kind::kUInt16:
      return py::int_(load<uint16_t>(p));
    case Kind::kInt32:
      return py::int_(load<int32_t>(p));
    case Kind::kUInt32:
      return py::int_(load<uint32_t>(p));
    case Kind::kInt64:
      return py::int_(load<int64_t>(p));
    case Kind::kUInt64:
      return py::int_(load<uint64_t>(p));
    case Kind::kFloat32:
      return py::float_(static_cast<double>(load<float>(p)));
    case Kind::kFloat64:
      return py::float_(load<double>(p));
    case Kind::kString: {
      size_t n = ::strnlen(p, f.string_capacity);
      return py::reinterpret_steal<py::object>(PyUnicode_DecodeUTF8(p, static_cast<ssize_t>(n), "replace"));
    }
    case Kind::kVarString: {
      auto sv = reinterpret_cast<const msg::VarString*>(p)->view();
      return py::reinterpret_steal<py::object>(
          PyUnicode_DecodeUTF8(sv.data(), static_cast<ssize_t>(sv.size()), "replace"));
    }
    case Kind::kTime:
      return timeClass()(py::int_(load<uint32_t>(p)), py::int_(load<uint32_t>(p + 4)));
    case Kind::kDuration:
      return durationClass()(py::int_(load<int32_t>(p)), py::int_(load<int32_t>(p + 4)));
    case Kind::kStruct:
      return decodeStruct(*f.nested(), p, owner);
  }
  return py::none();
}

// ---- encoding ----

std::string fieldPath(const std::string& where, const char* name) {
  return where + "." + name;
}

[[noreturn]] void badValue(const std::string& where, const std::string& what) {
  throw py::type_error(where + ": " + what);
}

std::string typeName(py::handle v) {
  return py::str(py::type::handle_of(v).attr("__name__"));
}

/// the alignment of an array's elements in a chunk, as the C++ side lays them out
size_t alignOf(const Field& f) {
  if (f.kind == Kind::kStruct) return f.nested()->align;
  if (f.kind == Kind::kVarString || f.kind == Kind::kTime || f.kind == Kind::kDuration) return 4;
  return std::max<size_t>(std::min<size_t>(f.elem_size, 8), 1);
}

/// a bump allocator: counts on the first pass, writes on the second
struct Room {
  char* base;
  size_t used;
  void* alloc(size_t bytes, size_t align) {
    size_t start = (used + align - 1) / align * align;
    used = start + bytes;
    return base ? base + start : nullptr;
  }
};

void putStruct(const TypeInfo& t, py::handle obj, char* dst, Room& room, const std::string& where);

template <class T>
void putInt(py::handle v, char* dst, const std::string& where) {
  if (PyFloat_Check(v.ptr()) || !PyIndex_Check(v.ptr())) badValue(where, "expected an integer, got " + typeName(v));
  py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
  int overflow = 0;
  if constexpr (std::is_signed_v<T>) {
    long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow || x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max())
      throw py::value_error(where + ": " + std::string(py::str(v)) + " does not fit the field");
    if (dst) {
      T y = static_cast<T>(x);
      std::memcpy(dst, &y, sizeof y);
    }
  } else {
    if (PyObject_RichCompareBool(i.ptr(), py::int_(0).ptr(), Py_LT) == 1)
      throw py::value_error(where + ": " + std::string(py::str(v)) + " does not fit the field (unsigned)");
    unsigned long long x = PyLong_AsUnsignedLongLong(i.ptr());
    if (PyErr_Occurred() || x > std::numeric_limits<T>::max()) {
      PyErr_Clear();
      throw py::value_error(where + ": " + std::string(py::str(v)) + " does not fit the field");
    }
    if (dst) {
      T y = static_cast<T>(x);
      std::memcpy(dst, &y, sizeof y);
    }
  }
}

double number(py::handle v, const std::string& where) {
  if (PyUnicode_Check(v.ptr()) || PyBytes_Check(v.ptr()) || !PyNumber_Check(v.ptr()))
    badValue(where, "expected a number, got " + typeName(v));
  double d = PyFloat_AsDouble(v.ptr());
  if (d == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return d;
}

std::string text(py::handle v, const std::string& where) {
  if (!PyUnicode_Check(v.ptr())) badValue(where, "expected a str, got " + typeName(v));
  Py_ssize_t n = 0;
  const char* s = PyUnicode_AsUTF8AndSize(v.ptr(), &n);
  if (!s) throw py::error_already_set();
  return std::string(s, static_cast<size_t>(n));
}

void putTime(py::handle v, char* dst, const std::string& where, bool duration) {
  py::object secs, nsecs;
  if (PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr())) {
    double d = number(v, where);
    if (!std::isfinite(d)) throw py::value_error(where + ": not a finite time");
    double s = std::floor(d);
    secs = py::int_(static_cast<long long>(s));
    nsecs = py::int_(static_cast<long long>(std::llround((d - s) * 1e9)));
  } else if (py::hasattr(v, "secs") && py::hasattr(v, "nsecs")) {
    secs = v.attr("secs");
    nsecs = v.attr("nsecs");
  } else {
    badValue(where, std::string("expected a ") + (duration ? "Duration" : "Time") + " or seconds, got " + typeName(v));
  }
  if (duration) {
    putInt<int32_t>(secs, dst, where + ".secs");
    putInt<int32_t>(nsecs, dst ? dst + 4 : nullptr, where + ".nsecs");
  } else {
    putInt<uint32_t>(secs, dst, where + ".secs");
    putInt<uint32_t>(nsecs, dst ? dst + 4 : nullptr, where + ".nsecs");
  }
}

void putScalar(const Field& f, py::handle v, char* dst, Room& room, const std::string& where) {
  switch (f.kind) {
    case Kind::kBool:
      if (!PyBool_Check(v.ptr()) && !PyLong_Check(v.ptr()) && !py::isinstance(v, numpyModule().attr("bool_")))
        badValue(where, "expected a bool, got " + typeName(v));
      if (dst) *dst = PyObject_IsTrue(v.ptr()) ? 1 : 0;
      return;
    case Kind::kInt8:
      return putInt<int8_t>(v, dst, where);
    case Kind::kUInt8:
      return putInt<uint8_t>(v, dst, where);
    case Kind::kInt16:
      return putInt<int16_t>(v, dst, where);
    case Kind::kUInt16:
      return putInt<uint16_t>(v, dst, where);
    case Kind::kInt32:
      return putInt<int32_t>(v, dst, where);
    case Kind::kUInt32:
      return putInt<uint32_t>(v, dst, where);
    case Kind::kInt64:
      return putInt<int64_t>(v, dst, where);
    case Kind::kUInt64:
      return putInt<uint64_t>(v, dst, where);
    case Kind::kFloat32: {
      auto x = static_cast<float>(number(v, where));
      if (dst) std::memcpy(dst, &x, 4);
      return;
    }
    case Kind::kFloat64: {
      double x = number(v, where);
      if (dst) std::memcpy(dst, &x, 8);
      return;
    }
    case Kind::kString: {
      std::string s = text(v, where);
      if (s.size() > f.string_capacity - 1)
        throw py::value_error(where + ": " + std::to_string(s.size()) + " bytes exceed the field's " +
                              std::to_string(f.string_capacity - 1));
      if (dst) std::memcpy(dst, s.data(), s.size());
      return;
    }
    case Kind::kVarString: {
      std::string s = text(v, where);
      void* at = room.alloc(s.size(), 1);
      if (dst) {
        if (!s.empty()) std::memcpy(at, s.data(), s.size());
        reinterpret_cast<msg::VarString*>(dst)->bind(s.empty() ? dst : at, static_cast<uint32_t>(s.size()));
      }
      return;
    }
    case Kind::kTime:
    case Kind::kDuration:
      return putTime(v, dst, where, f.kind == Kind::kDuration);
    case Kind::kStruct: {
      const TypeInfo& n = *f.nested();
      if (!py::isinstance(v, entryOf(n).cls))
        badValue(where, std::string("expected a ") + n.name + ", got " + typeName(v));
      return putStruct(n, v, dst, room, where);
    }
  }
}

void putField(const Field& f, py::handle v, char* dst, Room& room, const std::string& where) {
  if (!f.var_array && !f.fixed_count) return putScalar(f, v, dst, room, where);
  if (PyUnicode_Check(v.ptr()) || !PySequence_Check(v.ptr()))
    if (!py::isinstance<py::array>(v)) badValue(where, "expected a sequence, got " + typeName(v));
  Py_ssize_t n = PyObject_Length(v.ptr());
  if (n < 0) throw py::error_already_set();
  if (f.fixed_count && static_cast<size_t>(n) != f.fixed_count)
    throw py::value_error(where + ": expected " + std::to_string(f.fixed_count) + " values, got " + std::to_string(n));
  char* elems = dst;
  if (f.var_array) {
    if (static_cast<size_t>(n) > std::numeric_limits<uint32_t>::max() / std::max<uint32_t>(f.elem_size, 1))
      throw py::value_error(where + ": too many elements");
    void* at = room.alloc(static_cast<size_t>(n) * f.elem_size, alignOf(f));
    elems = static_cast<char*>(at);
    if (dst) reinterpret_cast<msg::Array<char>*>(dst)->bind(n ? elems : dst, static_cast<uint32_t>(n));
  }
  if (numeric(f.kind)) {
    // numbers of a kind the field holds (no text, no fractions into integers, nothing out of
    // the field's range), then one conversion by numpy and one copy
    py::array given = numpyModule().attr("asarray")(v);
    if (given.ndim() != 1)
      throw py::value_error(where + ": expected a 1-D array, got " + std::to_string(given.ndim()) + "-D");
    char have = given.dtype().kind();
    bool integral = f.kind != Kind::kFloat32 && f.kind != Kind::kFloat64 && f.kind != Kind::kBool;
    if (!(have == 'b' || have == 'i' || have == 'u' || (have == 'f' && !integral) ||
          (have == 'b' && f.kind == Kind::kBool)))
      badValue(where, std::string("expected an array of ") + (integral ? "integers" : "numbers") + ", got dtype " +
                          std::string(py::str(given.dtype())));
    if (integral && n > 0) {
      py::object info = numpyModule().attr("iinfo")(dtypeOf(f.kind));
      py::object lo = given.attr("min")(), hi = given.attr("max")();
      if (PyObject_RichCompareBool(lo.ptr(), info.attr("min").ptr(), Py_LT) == 1 ||
          PyObject_RichCompareBool(hi.ptr(), info.attr("max").ptr(), Py_GT) == 1)
        throw py::value_error(where + ": values from " + std::string(py::str(lo)) + " to " + std::string(py::str(hi)) +
                              " do not fit " + std::string(py::str(dtypeOf(f.kind))));
    }
    if (elems && n) {
      py::array a = numpyModule().attr("ascontiguousarray")(given, dtypeOf(f.kind));
      std::memcpy(elems, a.data(), static_cast<size_t>(n) * f.elem_size);
    }
    return;
  }
  py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
  for (Py_ssize_t i = 0; i < n; ++i)
    putScalar(f, seq[static_cast<size_t>(i)], elems ? elems + static_cast<size_t>(i) * f.elem_size : nullptr, room,
              where + "[" + std::to_string(i) + "]");
}

void putStruct(const TypeInfo& t, py::handle obj, char* dst, Room& room, const std::string& where) {
  const ClassEntry& e = entryOf(t);
  for (size_t i = 0; i < t.fields.size(); ++i) {
    const Field& f = t.fields[i];
    PyObject* v = PyObject_GetAttr(obj.ptr(), e.names[i].ptr());
    if (!v) {
      PyErr_Clear();
      throw py::type_error(fieldPath(where, f.name) + ": not set");
    }
    py::object hold = py::reinterpret_steal<py::object>(v);
    putField(f, hold, dst ? dst + f.offset : nullptr, room, fieldPath(where, f.name));
  }
}

}  // namespace

void registerClass(const std::string& type, py::object cls) {
  const TypeInfo* t = msg::findType(type);
  if (!t) throw py::value_error("no SDK message type " + type);
  ClassEntry e;
  e.cls = std::move(cls);
  for (const Field& f : t->fields)
    e.names.push_back(py::reinterpret_steal<py::object>(PyUnicode_InternFromString(f.name)));
  classes()[t] = std::move(e);
}

void registerTimeClasses(py::object time_cls, py::object duration_cls) {
  timeClass() = std::move(time_cls);
  durationClass() = std::move(duration_cls);
}

py::object classOf(const msg::TypeInfo& t) {
  return entryOf(t).cls;
}

const msg::TypeInfo& typeFrom(py::handle cls_or_name) {
  std::string name;
  if (PyUnicode_Check(cls_or_name.ptr()))
    name = py::str(cls_or_name);
  else if (py::hasattr(cls_or_name, "_type"))
    name = py::str(cls_or_name.attr("_type"));
  else
    throw py::type_error("expected a message class (catsim.msg.geometry_msgs.Twist) or a type name, got " +
                         typeName(cls_or_name));
  const TypeInfo* t = msg::findType(name);
  if (!t) throw py::value_error("unknown message type " + name + " (catsim-topic types lists them)");
  return *t;
}

py::object decode(const msg::TypeInfo& t, const void* chunk, size_t size) {
  py::object owner = py::reinterpret_steal<py::object>(
      PyByteArray_FromStringAndSize(static_cast<const char*>(chunk), static_cast<ssize_t>(size)));
  if (!owner) throw py::error_already_set();
  return decodeStruct(t, PyByteArray_AsString(owner.ptr()), owner);
}

Encoder::Encoder(const msg::TypeInfo& t, py::handle obj, std::string where)
    : t_(t), obj_(obj), where_(std::move(where)) {
  if (!py::isinstance(obj, entryOf(t).cls))
    throw py::type_error(where_ + ": expected a " + std::string(t.name) + ", got " +
                         (py::hasattr(obj, "_type") ? std::string(py::str(obj.attr("_type"))) : typeName(obj)));
  Room counter{nullptr, t.size};
  putStruct(t, obj, nullptr, counter, t.name);
  size_ = counter.used;
}

void Encoder::write(void* dst) const {
  Room room{static_cast<char*>(dst), t_.size};
  putStruct(t_, obj_, static_cast<char*>(dst), room, t_.name);
}

}  // namespace catsim::python
