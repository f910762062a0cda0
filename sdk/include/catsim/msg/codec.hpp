// Generic message codec: any catsim message, driven by its TypeInfo alone.
//
// - serialize():   chunk layout -> ROS 1 wire bytes (what rosbag and ROS nodes read)
// - decodedSize(), deserialize(): ROS 1 wire bytes -> chunk layout
// - toYaml():      rostopic-echo style text
// - flatten():     bagpy-style columns (`linear.x`, `ranges_0`, ...)
#pragma once

#include <catsim/msg/core.hpp>

#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace catsim::msg {

/// Bump allocator over the trailing part of a chunk. With a null base it only
/// counts, which sizes a chunk before it is loaned.
class Arena {
 public:
  Arena(void* base, size_t capacity, size_t used) : base_(static_cast<char*>(base)), cap_(capacity), used_(used) {}
  /// room for n elements of `size` bytes aligned to `align`; nullptr when full or counting
  void* alloc(size_t n, size_t size, size_t align) {
    size_t start = (used_ + align - 1) / align * align;
    size_t end = start + n * size;
    if (base_ && end > cap_) {
      overflow_ = true;
      return nullptr;
    }
    used_ = end;
    return base_ ? base_ + start : nullptr;
  }
  [[nodiscard]] size_t used() const { return used_; }
  [[nodiscard]] bool overflowed() const { return overflow_; }
  [[nodiscard]] bool counting() const { return base_ == nullptr; }

 private:
  char* base_;
  size_t cap_;
  size_t used_;
  bool overflow_{false};
};

namespace detail {
inline size_t alignOfKind(const Field& f) {
  if (f.kind == Kind::kStruct) return f.nested()->align;
  if (f.kind == Kind::kString) return 1;
  if (f.kind == Kind::kTime || f.kind == Kind::kDuration || f.kind == Kind::kVarString) return 4;
  return f.elem_size;
}
inline size_t wireSizeOfPrimitive(Kind k) {
  switch (k) {
    case Kind::kBool:
    case Kind::kInt8:
    case Kind::kUInt8:
      return 1;
    case Kind::kInt16:
    case Kind::kUInt16:
      return 2;
    case Kind::kInt32:
    case Kind::kUInt32:
    case Kind::kFloat32:
      return 4;
    case Kind::kInt64:
    case Kind::kUInt64:
    case Kind::kFloat64:
    case Kind::kTime:
    case Kind::kDuration:
      return 8;
    default:
      return 0;
  }
}
inline void putU32(std::string& out, uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);  // little-endian hosts only (x86_64, aarch64)
  out.append(b, 4);
}

inline void serializeValue(const Field& f, const char* p, std::string& out);

/// true when a struct's bytes in memory are exactly its ROS 1 bytes (fixed-size
/// fields back to back, no padding): Vector3, Pose, Twist, PoseWithCovariance, ...
inline bool isPlain(const TypeInfo& t) {
  thread_local std::vector<std::pair<const TypeInfo*, bool>> cache;
  for (auto& [k, v] : cache)
    if (k == &t) return v;
  uint32_t at = 0;
  bool plain = true;
  for (const Field& f : t.fields) {
    if (f.var_array || f.kind == Kind::kString || f.kind == Kind::kVarString || f.kind == Kind::kBool ||
        (f.kind == Kind::kStruct && !isPlain(*f.nested())) || f.offset != at) {
      plain = false;
      break;
    }
    at += f.elem_size * (f.fixed_count ? f.fixed_count : 1);
  }
  plain = plain && at == t.size;
  cache.emplace_back(&t, plain);
  return plain;
}

/// elements of this field are copied to the wire as they lie in memory
inline bool isPlainElement(const Field& f) {
  if (f.kind == Kind::kStruct) return isPlain(*f.nested());
  return f.kind != Kind::kString && f.kind != Kind::kVarString && f.kind != Kind::kBool;
}

inline void serializeStruct(const TypeInfo& t, const char* base, std::string& out) {
  if (isPlain(t)) {
    out.append(base, t.size);
    return;
  }
  for (const Field& f : t.fields) {
    const char* p = base + f.offset;
    if (f.var_array) {
      auto* arr = reinterpret_cast<const Array<char>*>(p);
      uint32_t n = arr->size();
      putU32(out, n);
      const char* e = n ? p + arr->offset_ : nullptr;
      if (n && isPlainElement(f))
        out.append(e, size_t{n} * f.elem_size);
      else
        for (uint32_t i = 0; i < n; ++i) serializeValue(f, e + size_t{i} * f.elem_size, out);
    } else if (f.fixed_count) {
      if (isPlainElement(f))
        out.append(p, size_t{f.fixed_count} * f.elem_size);
      else
        for (uint32_t i = 0; i < f.fixed_count; ++i) serializeValue(f, p + size_t{i} * f.elem_size, out);
    } else {
      serializeValue(f, p, out);
    }
  }
}

inline void serializeValue(const Field& f, const char* p, std::string& out) {
  switch (f.kind) {
    case Kind::kStruct:
      serializeStruct(*f.nested(), p, out);
      return;
    case Kind::kString: {
      size_t n = ::strnlen(p, f.string_capacity);
      putU32(out, static_cast<uint32_t>(n));
      out.append(p, n);
      return;
    }
    case Kind::kVarString: {
      auto sv = reinterpret_cast<const VarString*>(p)->view();
      putU32(out, static_cast<uint32_t>(sv.size()));
      out.append(sv.data(), sv.size());
      return;
    }
    case Kind::kBool:
      out.push_back(*reinterpret_cast<const bool*>(p) ? 1 : 0);
      return;
    default:
      out.append(p, wireSizeOfPrimitive(f.kind));
      return;
  }
}

/// reads ROS 1 bytes; every read is bounds-checked
struct Reader {
  const uint8_t* p;
  size_t n;
  size_t pos{0};
  std::string* err;
  bool fail(const std::string& what) {
    if (err && err->empty()) *err = what;
    return false;
  }
  bool need(size_t k, const char* field) {
    if (n - pos < k) return fail(std::string("message ends inside field '") + field + "'");
    return true;
  }
};

inline bool decodeStruct(const TypeInfo& t, Reader& r, char* dst, Arena& a);

inline bool decodeValue(const Field& f, Reader& r, char* dst, Arena& a) {
  switch (f.kind) {
    case Kind::kStruct:
      return decodeStruct(*f.nested(), r, dst, a);
    case Kind::kString:
    case Kind::kVarString: {
      if (!r.need(4, f.name)) return false;
      uint32_t len;
      std::memcpy(&len, r.p + r.pos, 4);
      r.pos += 4;
      if (!r.need(len, f.name)) return false;
      if (f.kind == Kind::kString) {
        if (len > f.string_capacity - 1)
          return r.fail(std::string("field '") + f.name + "': string of " + std::to_string(len) +
                        " bytes exceeds its capacity of " + std::to_string(f.string_capacity - 1));
        if (dst) {
          std::memcpy(dst, r.p + r.pos, len);
          std::memset(dst + len, 0, f.string_capacity - len);
        }
      } else {
        void* room = a.alloc(len, 1, 1);
        if (dst) {
          if (len && !room) return r.fail("chunk too small");
          if (len) std::memcpy(room, r.p + r.pos, len);
          reinterpret_cast<VarString*>(dst)->bind(len ? room : dst, len);
        }
      }
      r.pos += len;
      return true;
    }
    case Kind::kBool:
      if (!r.need(1, f.name)) return false;
      if (dst) *reinterpret_cast<bool*>(dst) = r.p[r.pos] != 0;
      r.pos += 1;
      return true;
    default: {
      size_t k = wireSizeOfPrimitive(f.kind);
      if (!r.need(k, f.name)) return false;
      if (dst) std::memcpy(dst, r.p + r.pos, k);
      r.pos += k;
      return true;
    }
  }
}

inline bool decodeStruct(const TypeInfo& t, Reader& r, char* dst, Arena& a) {
  for (const Field& f : t.fields) {
    char* p = dst ? dst + f.offset : nullptr;
    if (f.var_array) {
      if (!r.need(4, f.name)) return false;
      uint32_t count;
      std::memcpy(&count, r.p + r.pos, 4);
      r.pos += 4;
      // each element needs at least one wire byte unless it is an empty struct
      if (count > r.n - r.pos && f.kind != Kind::kStruct)
        return r.fail(std::string("field '") + f.name + "': array count " + std::to_string(count) +
                      " is larger than the message");
      if (count > r.n) return r.fail(std::string("field '") + f.name + "': array count is larger than the message");
      char* elems = static_cast<char*>(a.alloc(count, f.elem_size, alignOfKind(f)));
      if (dst) {
        if (count && !elems) return r.fail("chunk too small");
        std::memset(elems, 0, size_t{count} * f.elem_size);
        reinterpret_cast<Array<char>*>(p)->bind(count ? elems : p, count);
      }
      for (uint32_t i = 0; i < count; ++i)
        if (!decodeValue(f, r, elems ? elems + size_t{i} * f.elem_size : nullptr, a)) return false;
    } else if (f.fixed_count) {
      for (uint32_t i = 0; i < f.fixed_count; ++i)
        if (!decodeValue(f, r, p ? p + size_t{i} * f.elem_size : nullptr, a)) return false;
    } else if (!decodeValue(f, r, p, a)) {
      return false;
    }
  }
  return true;
}
}  // namespace detail

namespace detail {
inline bool validStruct(const TypeInfo& t, const char* base, const char* begin, const char* end, int depth);
inline bool validValue(const Field& f, const char* p, const char* begin, const char* end, int depth) {
  if (f.kind == Kind::kStruct) return validStruct(*f.nested(), p, begin, end, depth + 1);
  if (f.kind == Kind::kVarString) {
    auto* v = reinterpret_cast<const VarString*>(p);
    if (v->size_ == 0) return true;
    const char* e = p + v->offset_;
    return e >= begin && e <= end && static_cast<size_t>(end - e) >= v->size_;
  }
  return true;
}
inline bool validStruct(const TypeInfo& t, const char* base, const char* begin, const char* end, int depth) {
  if (depth > 16 || base < begin || static_cast<size_t>(end - base) < t.size) return false;
  for (const Field& f : t.fields) {
    const char* p = base + f.offset;
    uint32_t n = f.fixed_count ? f.fixed_count : 1;
    const char* e = p;
    if (f.var_array) {
      auto* arr = reinterpret_cast<const Array<char>*>(p);
      n = arr->size();
      if (n == 0) continue;
      e = p + arr->offset_;
      if (e < begin || e > end || static_cast<size_t>(end - e) / f.elem_size < n) return false;
    }
    if (f.kind == Kind::kStruct || f.kind == Kind::kVarString)
      for (uint32_t i = 0; i < n; ++i)
        if (!validValue(f, e + size_t{i} * f.elem_size, begin, end, depth)) return false;
  }
  return true;
}
}  // namespace detail

/// true when every array of a received chunk of `size` bytes lies inside it
/// (check this before decoding a chunk from a publisher you do not trust)
inline bool validateLayout(const TypeInfo& t, const void* msg, size_t size) {
  const char* b = static_cast<const char*>(msg);
  return detail::validStruct(t, b, b, b + size, 0);
}

/// appends the ROS 1 serialisation of `msg` to `out`
inline void serialize(const TypeInfo& t, const void* msg, std::string& out) {
  detail::serializeStruct(t, static_cast<const char*>(msg), out);
}

/// the chunk size a ROS 1 message needs once decoded, or nullopt (with `err`) when malformed
inline std::optional<size_t> decodedSize(const TypeInfo& t, const void* bytes, size_t n, std::string* err = nullptr) {
  detail::Reader r{static_cast<const uint8_t*>(bytes), n, 0, err};
  Arena counter(nullptr, 0, t.size);
  if (!detail::decodeStruct(t, r, nullptr, counter)) return std::nullopt;
  if (r.pos != n) {
    if (err) *err = std::to_string(n - r.pos) + " bytes left over after the message";
    return std::nullopt;
  }
  return counter.used();
}

/// decodes ROS 1 bytes into `out` (capacity from decodedSize); false with `err` on malformed input
inline bool deserialize(const TypeInfo& t, const void* bytes, size_t n, void* out, size_t capacity,
                        std::string* err = nullptr) {
  if (capacity < t.size) return false;
  std::memset(out, 0, capacity);
  detail::Reader r{static_cast<const uint8_t*>(bytes), n, 0, err};
  Arena arena(out, capacity, t.size);
  return detail::decodeStruct(t, r, static_cast<char*>(out), arena) && r.pos == n;
}

/// shortest text that reads back to the same double, Python-repr style ("1.0", "0.1", "inf")
inline std::string formatDouble(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Python's repr: the shortest digits that round-trip, in positional notation
  // for exponents -4..15 and scientific ("1e+16", "1.5e-05") outside
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  size_t e = sci.find('e');
  int exp = std::stoi(sci.substr(e + 1));
  if (exp < -4 || exp >= 16) return sci;
  std::string digits;
  bool neg = sci[0] == '-';
  for (size_t i = neg ? 1 : 0; i < e; ++i)
    if (sci[i] != '.') digits += sci[i];
  std::string out;
  if (exp < 0) {
    out = "0." + std::string(static_cast<size_t>(-exp - 1), '0') + digits;
  } else if (static_cast<size_t>(exp) + 1 >= digits.size()) {
    out = digits + std::string(static_cast<size_t>(exp) + 1 - digits.size(), '0') + ".0";
  } else {
    out = digits.substr(0, static_cast<size_t>(exp) + 1) + "." + digits.substr(static_cast<size_t>(exp) + 1);
  }
  return neg ? "-" + out : out;
}

namespace detail {
inline std::string scalarText(const Field& f, const char* p, bool quote_strings) {
  switch (f.kind) {
    case Kind::kBool:
      return *reinterpret_cast<const bool*>(p) ? "True" : "False";
    case Kind::kInt8:
      return std::to_string(*reinterpret_cast<const int8_t*>(p));
    case Kind::kUInt8:
      return std::to_string(*reinterpret_cast<const uint8_t*>(p));
    case Kind::kInt16:
      return std::to_string(*reinterpret_cast<const int16_t*>(p));
    case Kind::kUInt16:
      return std::to_string(*reinterpret_cast<const uint16_t*>(p));
    case Kind::kInt32:
      return std::to_string(*reinterpret_cast<const int32_t*>(p));
    case Kind::kUInt32:
      return std::to_string(*reinterpret_cast<const uint32_t*>(p));
    case Kind::kInt64:
      return std::to_string(*reinterpret_cast<const int64_t*>(p));
    case Kind::kUInt64:
      return std::to_string(*reinterpret_cast<const uint64_t*>(p));
    case Kind::kFloat32:
      return formatDouble(*reinterpret_cast<const float*>(p));
    case Kind::kFloat64:
      return formatDouble(*reinterpret_cast<const double*>(p));
    case Kind::kString:
    case Kind::kVarString: {
      std::string_view sv = f.kind == Kind::kString ? std::string_view(p, ::strnlen(p, f.string_capacity))
                                                    : reinterpret_cast<const VarString*>(p)->view();
      if (!quote_strings) return std::string(sv);
      std::string q = "\"";
      for (char c : sv) {
        if (c == '"' || c == '\\') q += '\\';
        if (c == '\n') {
          q += "\\n";
          continue;
        }
        q += c;
      }
      return q + "\"";
    }
    default:
      return "?";
  }
}

inline void yamlStruct(const TypeInfo& t, const char* base, std::string& out, int indent);

inline void yamlTime(const char* p, bool is_duration, std::string& out, int indent) {
  std::string pad(indent + 2, ' ');
  int64_t s, ns;
  if (is_duration) {
    auto* d = reinterpret_cast<const Duration*>(p);
    s = d->sec, ns = d->nsec;
  } else {
    auto* t = reinterpret_cast<const Time*>(p);
    s = t->sec, ns = t->nsec;
  }
  out += "\n" + pad + "secs: " + std::to_string(s) + "\n" + pad + "nsecs: " + std::to_string(ns);
}

inline void yamlElement(const Field& f, const char* p, std::string& out, int indent) {
  if (f.kind == Kind::kStruct) {
    yamlStruct(*f.nested(), p, out, indent + 2);
  } else if (f.kind == Kind::kTime || f.kind == Kind::kDuration) {
    yamlTime(p, f.kind == Kind::kDuration, out, indent);
  } else {
    out += " " + scalarText(f, p, true);
  }
}

inline void yamlStruct(const TypeInfo& t, const char* base, std::string& out, int indent) {
  std::string pad(indent, ' ');
  for (const Field& f : t.fields) {
    const char* p = base + f.offset;
    out += "\n" + pad + f.name + ":";
    uint32_t n = f.fixed_count;
    const char* e = p;
    if (f.var_array) {
      auto* arr = reinterpret_cast<const Array<char>*>(p);
      n = arr->size();
      e = n ? p + arr->offset_ : nullptr;
    }
    if (!f.var_array && !f.fixed_count) {
      yamlElement(f, p, out, indent);
    } else if (f.kind == Kind::kStruct || f.kind == Kind::kTime || f.kind == Kind::kDuration) {
      if (n == 0) out += " []";
      for (uint32_t i = 0; i < n; ++i) {
        out += "\n" + pad + "  -";
        std::string item;
        yamlElement(f, e + size_t{i} * f.elem_size, item, indent + 2);
        // the first line of a list item sits right after the dash
        if (!item.empty() && item[0] == '\n') item.erase(0, item.find_first_not_of(" \n"));
        out += " " + item;
      }
    } else {
      out += " [";
      for (uint32_t i = 0; i < n; ++i) {
        if (i) out += ", ";
        out += scalarText(f, e + size_t{i} * f.elem_size, true);
      }
      out += "]";
    }
  }
}

inline void flattenValue(const Field& f, const char* p, const std::string& name,
                         std::vector<std::pair<std::string, std::string>>& out);

inline void flattenStruct(const TypeInfo& t, const char* base, const std::string& prefix,
                          std::vector<std::pair<std::string, std::string>>& out) {
  for (const Field& f : t.fields) {
    const char* p = base + f.offset;
    std::string name = prefix + f.name;
    if (f.var_array || f.fixed_count) {
      uint32_t n = f.fixed_count;
      const char* e = p;
      if (f.var_array) {
        auto* arr = reinterpret_cast<const Array<char>*>(p);
        n = arr->size();
        e = n ? p + arr->offset_ : nullptr;
      }
      for (uint32_t i = 0; i < n; ++i)
        flattenValue(f, e + size_t{i} * f.elem_size, name + "_" + std::to_string(i), out);
    } else {
      flattenValue(f, p, name, out);
    }
  }
}

inline void flattenValue(const Field& f, const char* p, const std::string& name,
                         std::vector<std::pair<std::string, std::string>>& out) {
  if (f.kind == Kind::kStruct) {
    flattenStruct(*f.nested(), p, name + ".", out);
  } else if (f.kind == Kind::kTime || f.kind == Kind::kDuration) {
    auto* t = reinterpret_cast<const uint32_t*>(p);
    bool d = f.kind == Kind::kDuration;
    out.emplace_back(name + ".secs", d ? std::to_string(static_cast<int32_t>(t[0])) : std::to_string(t[0]));
    out.emplace_back(name + ".nsecs", d ? std::to_string(static_cast<int32_t>(t[1])) : std::to_string(t[1]));
  } else {
    out.emplace_back(name, scalarText(f, p, false));
  }
}
}  // namespace detail

/// rostopic-echo style text of a message (no trailing newline, no "---")
inline std::string toYaml(const TypeInfo& t, const void* msg) {
  std::string out;
  detail::yamlStruct(t, static_cast<const char*>(msg), out, 0);
  if (!out.empty() && out[0] == '\n') out.erase(0, 1);
  return out;
}

/// bagpy-style flattened (column, value) pairs
inline std::vector<std::pair<std::string, std::string>> flatten(const TypeInfo& t, const void* msg) {
  std::vector<std::pair<std::string, std::string>> out;
  detail::flattenStruct(t, static_cast<const char*>(msg), "", out);
  return out;
}

}  // namespace catsim::msg
