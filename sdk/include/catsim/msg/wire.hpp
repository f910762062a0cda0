// ROS 1 wire bytes for any catsim message, driven by its TypeInfo alone:
// what rosbag, ROS nodes and the bridge read and write.
//
//   std::string bytes; msg::serialize(info, chunk, bytes);           // chunk -> ROS 1
//   auto n = msg::decodedSize(info, bytes.data(), bytes.size());     // ROS 1 -> chunk size
//   msg::deserialize(info, bytes.data(), bytes.size(), out, *n);     // ROS 1 -> chunk
//   msg::validateLayout(info, chunk, size);                          // a chunk from another process
#pragma once

#include <catsim/msg/arena.hpp>
#include <catsim/msg/core.hpp>
#include <catsim/msg/walk.hpp>

#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace catsim::msg {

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

inline void serializeStruct(const TypeInfo& t, const char* base, std::string& out);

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

inline void serializeStruct(const TypeInfo& t, const char* base, std::string& out) {
  if (isPlain(t)) {
    out.append(base, t.size);
    return;
  }
  forEachField(t, base, [&](const FieldElems& e) {
    if (e.field->var_array) putU32(out, e.count);
    if (e.count && isPlainElement(*e.field))
      out.append(e.data, size_t{e.count} * e.field->elem_size);
    else
      for (uint32_t i = 0; i < e.count; ++i) serializeValue(*e.field, e.at(i), out);
    return true;
  });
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

// the one walk that goes the other way: from wire bytes into a chunk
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
    } else {
      uint32_t n = f.fixed_count ? f.fixed_count : 1;
      for (uint32_t i = 0; i < n; ++i)
        if (!decodeValue(f, r, p ? p + size_t{i} * f.elem_size : nullptr, a)) return false;
    }
  }
  return true;
}

inline bool validStruct(const TypeInfo& t, const char* base, const char* begin, const char* end, int depth) {
  if (depth > 16 || base < begin || static_cast<size_t>(end - base) < t.size) return false;
  return forEachField(t, base, [&](const FieldElems& e) {
    const Field& f = *e.field;
    if (e.count == 0) return true;
    if (f.var_array && (e.data < begin || e.data > end || static_cast<size_t>(end - e.data) / f.elem_size < e.count))
      return false;
    for (uint32_t i = 0; i < e.count && (f.kind == Kind::kStruct || f.kind == Kind::kVarString); ++i) {
      const char* p = e.at(i);
      if (f.kind == Kind::kStruct && !validStruct(*f.nested(), p, begin, end, depth + 1)) return false;
      if (f.kind == Kind::kVarString) {
        auto* v = reinterpret_cast<const VarString*>(p);
        const char* s = p + v->offset_;
        if (v->size_ && (s < begin || s > end || static_cast<size_t>(end - s) < v->size_)) return false;
      }
    }
    return true;
  });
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

}  // namespace catsim::msg
