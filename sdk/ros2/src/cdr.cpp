#include <catsim/ros2/types.hpp>

#include <catsim/error.hpp>
#include <catsim/msg/arena.hpp>
#include <catsim/msg/walk.hpp>
#include <catsim/msg/wire.hpp>

#include <algorithm>

#include <cstring>
#include <string_view>

namespace catsim::ros2 {

namespace {

class Writer {
 public:
  Writer() { out_.assign("\x00\x01\x00\x00", 4); }  // CDR_LE
  template <class T>
  void put(T v) {
    align(sizeof(T));
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // little-endian hosts only (x86_64, aarch64)
    out_.append(b, sizeof(T));
  }
  void str(std::string_view s) {
    put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    out_.append(s);
    out_.push_back('\0');
  }
  std::string take() { return std::move(out_); }

 private:
  void align(size_t n) {
    while ((out_.size() - 4) % n) out_.push_back('\0');
  }
  std::string out_;
};

const TypeDescription& lookup(const Description& d, const std::string& name) {
  for (auto& r : d.referenced)
    if (r.name == name) return r;
  throw Error("ros2: " + d.name + " refers to " + name + ", which its description lacks");
}

void writeStruct(const Description& d, const TypeDescription& td, const char* base, Writer& w);

void writeValue(const Description& d, const Field& f, const char* p, Writer& w) {
  const msg::Field& src = *f.from;
  switch (src.kind) {
    case msg::Kind::kStruct:
      writeStruct(d, lookup(d, f.nested), p, w);
      return;
    case msg::Kind::kTime: {
      msg::Time t;
      std::memcpy(&t, p, sizeof t);
      w.put<int32_t>(static_cast<int32_t>(t.sec));
      w.put<uint32_t>(t.nsec);
      return;
    }
    case msg::Kind::kDuration: {
      msg::Duration t;
      std::memcpy(&t, p, sizeof t);
      w.put<int32_t>(t.sec);
      w.put<uint32_t>(static_cast<uint32_t>(t.nsec));
      return;
    }
    case msg::Kind::kString:
      w.str(std::string_view(p, ::strnlen(p, src.string_capacity)));
      return;
    case msg::Kind::kVarString:
      w.str(reinterpret_cast<const msg::VarString*>(p)->view());
      return;
    case msg::Kind::kBool:
      w.put<uint8_t>(*reinterpret_cast<const bool*>(p) ? 1 : 0);
      return;
    default:
      break;
  }
  auto copy = [&](auto v) {
    std::memcpy(&v, p, sizeof v);
    w.put(v);
  };
  switch (src.kind) {
    case msg::Kind::kInt8:
      return copy(int8_t{});
    case msg::Kind::kUInt8:
      return copy(uint8_t{});
    case msg::Kind::kInt16:
      return copy(int16_t{});
    case msg::Kind::kUInt16:
      return copy(uint16_t{});
    case msg::Kind::kInt32:
      return copy(int32_t{});
    case msg::Kind::kUInt32:
      return copy(uint32_t{});
    case msg::Kind::kInt64:
      return copy(int64_t{});
    case msg::Kind::kUInt64:
      return copy(uint64_t{});
    case msg::Kind::kFloat32:
      return copy(float{});
    default:
      return copy(double{});
  }
}

// a field only ROS 2 has, by its rosidl type: zero, "", no elements
void writeEmpty(const Description& d, uint8_t id, const std::string& nested, Writer& w) {
  switch (id) {
    case kNested:
      for (const Field& g : lookup(d, nested).fields) {
        if (g.type_id >= kUnboundedSequenceOffset) {
          w.put<uint32_t>(0);
          continue;
        }
        uint64_t n = g.type_id >= kArrayOffset ? g.capacity : 1;
        for (uint64_t i = 0; i < n; ++i)
          writeEmpty(d, static_cast<uint8_t>(g.type_id >= kArrayOffset ? g.type_id - kArrayOffset : g.type_id),
                     g.nested, w);
      }
      return;
    case kString:
    case kBoundedString:
      return w.str("");
    case kBoolean:
    case kInt8:
    case kUInt8:
      return w.put<uint8_t>(0);
    case kInt16:
    case kUInt16:
      return w.put<uint16_t>(0);
    case kInt32:
    case kUInt32:
    case kFloat:
      return w.put<uint32_t>(0);
    default:
      return w.put<uint64_t>(0);
  }
}

void writeStruct(const Description& d, const TypeDescription& td, const char* base, Writer& w) {
  for (const Field& f : td.fields) {
    if (!f.from) {  // only ROS 2 has it
      if (f.type_id >= kUnboundedSequenceOffset)
        w.put<uint32_t>(0);
      else
        writeEmpty(d, f.type_id, f.nested, w);
      continue;
    }
    msg::FieldElems e = msg::elementsOf(*f.from, base);
    if (f.from->var_array) w.put<uint32_t>(e.count);
    for (uint32_t i = 0; i < e.count; ++i) writeValue(d, f, e.at(i), w);
  }
}

/// reads ROS 2 bytes; every read is bounds-checked, alignment counted from the payload's start
struct Reader {
  const uint8_t* p;
  size_t n;
  size_t pos{4};
  std::string* err;
  bool fail(const std::string& what) {
    if (err && err->empty()) *err = what;
    return false;
  }
  bool take(size_t k, size_t align, const std::string& field, const uint8_t** at) {
    while ((pos - 4) % align) ++pos;
    if (pos > n || n - pos < k) return fail("the message ends inside field '" + field + "'");
    *at = p + pos;
    pos += k;
    return true;
  }
  template <class T>
  bool get(T& v, const std::string& field) {
    const uint8_t* at = nullptr;
    if (!take(sizeof(T), sizeof(T), field, &at)) return false;
    std::memcpy(&v, at, sizeof(T));
    return true;
  }
};

bool readStruct(const Description& d, const TypeDescription& td, Reader& r, char* dst, msg::Arena& a);

bool readValue(const Description& d, const Field& f, Reader& r, char* dst, msg::Arena& a) {
  const msg::Field& src = *f.from;
  switch (src.kind) {
    case msg::Kind::kStruct:
      return readStruct(d, lookup(d, f.nested), r, dst, a);
    case msg::Kind::kTime:
    case msg::Kind::kDuration: {
      int32_t sec = 0;
      uint32_t nsec = 0;
      if (!r.get(sec, f.name + ".sec") || !r.get(nsec, f.name + ".nanosec")) return false;
      if (dst) {
        if (src.kind == msg::Kind::kTime) {
          msg::Time t{static_cast<uint32_t>(sec), nsec};
          std::memcpy(dst, &t, sizeof t);
        } else {
          msg::Duration t{sec, static_cast<int32_t>(nsec)};
          std::memcpy(dst, &t, sizeof t);
        }
      }
      return true;
    }
    case msg::Kind::kString:
    case msg::Kind::kVarString: {
      uint32_t len = 0;
      const uint8_t* at = nullptr;
      if (!r.get(len, f.name) || !r.take(len, 1, f.name, &at)) return false;
      if (len == 0 || at[len - 1] != 0) return r.fail("field '" + f.name + "': a string without its closing NUL");
      uint32_t k = len - 1;
      if (src.kind == msg::Kind::kString) {
        if (k > src.string_capacity - 1)
          return r.fail("field '" + f.name + "': a string of " + std::to_string(k) + " bytes, past its capacity of " +
                        std::to_string(src.string_capacity - 1));
        if (dst) std::memcpy(dst, at, k);
      } else {
        void* room = k ? a.alloc(k, 1, 1) : nullptr;
        if (dst && k) {
          if (!room) return r.fail("chunk too small");
          std::memcpy(room, at, k);
          reinterpret_cast<msg::VarString*>(dst)->bind(room, k);
        }
      }
      return true;
    }
    default: {
      size_t k = msg::detail::wireSizeOfPrimitive(src.kind);  // CDR's sizes are ROS 1's
      const uint8_t* at = nullptr;
      if (!r.take(k, k, f.name, &at)) return false;
      if (dst) {
        if (src.kind == msg::Kind::kBool)
          *reinterpret_cast<bool*>(dst) = *at != 0;
        else
          std::memcpy(dst, at, k);
      }
      return true;
    }
  }
}

// a field only ROS 2 has: read through (checked) and dropped
bool skip(const Description& d, const Field& f, Reader& r) {
  uint8_t id = f.type_id;
  uint64_t count = 1;
  if (id >= kUnboundedSequenceOffset) {
    uint32_t c = 0;
    if (!r.get(c, f.name)) return false;
    if (c > r.n - r.pos) return r.fail("field '" + f.name + "': a count past the message's end");
    count = c;
    id = static_cast<uint8_t>(id - kUnboundedSequenceOffset);
  } else if (id >= kArrayOffset) {
    count = f.capacity;
    id = static_cast<uint8_t>(id - kArrayOffset);
  }
  for (uint64_t i = 0; i < count; ++i) {
    const uint8_t* at = nullptr;
    switch (id) {
      case kNested:
        for (const Field& g : lookup(d, f.nested).fields)
          if (!skip(d, g, r)) return false;
        break;
      case kString:
      case kBoundedString: {
        uint32_t len = 0;
        if (!r.get(len, f.name) || !r.take(len, 1, f.name, &at)) return false;
        break;
      }
      case kBoolean:
      case kInt8:
      case kUInt8:
        if (!r.take(1, 1, f.name, &at)) return false;
        break;
      case kInt16:
      case kUInt16:
        if (!r.take(2, 2, f.name, &at)) return false;
        break;
      case kInt32:
      case kUInt32:
      case kFloat:
        if (!r.take(4, 4, f.name, &at)) return false;
        break;
      default:
        if (!r.take(8, 8, f.name, &at)) return false;
    }
  }
  return true;
}

bool readStruct(const Description& d, const TypeDescription& td, Reader& r, char* dst, msg::Arena& a) {
  for (const Field& f : td.fields) {
    if (!f.from) {  // only ROS 2 has it
      if (!skip(d, f, r)) return false;
      continue;
    }
    const msg::Field& src = *f.from;
    char* p = dst ? dst + src.offset : nullptr;
    if (src.var_array) {
      uint32_t count = 0;
      if (!r.get(count, f.name)) return false;
      if (count > r.n - r.pos && src.kind != msg::Kind::kStruct)
        return r.fail("field '" + f.name + "': a count of " + std::to_string(count) + ", past the message's end");
      if (count > r.n) return r.fail("field '" + f.name + "': a count past the message's end");
      char* elems =
          count ? static_cast<char*>(a.alloc(count, src.elem_size, std::max<size_t>(msg::detail::alignOfKind(src), 1)))
                : nullptr;
      if (dst && count) {
        if (!elems) return r.fail("chunk too small");
        std::memset(elems, 0, size_t{count} * src.elem_size);
        reinterpret_cast<msg::Array<char>*>(p)->bind(elems, count);
      }
      for (uint32_t i = 0; i < count; ++i)
        if (!readValue(d, f, r, elems ? elems + size_t{i} * src.elem_size : nullptr, a)) return false;
    } else {
      uint32_t n = src.fixed_count ? src.fixed_count : 1;
      for (uint32_t i = 0; i < n; ++i)
        if (!readValue(d, f, r, p ? p + size_t{i} * src.elem_size : nullptr, a)) return false;
    }
  }
  return true;
}

bool readAll(const msg::TypeInfo& type, const void* bytes, size_t n, char* dst, msg::Arena& a, std::string* err) {
  const auto* b = static_cast<const uint8_t*>(bytes);
  Reader r{b, n, 4, err};
  if (n < 4) return r.fail("fewer than the 4 bytes of the encapsulation header");
  if (b[0] != 0 || b[1] != 1)
    return r.fail(b[0] == 0 && b[1] == 0 ? "big-endian CDR (CDR_BE), which this bridge does not read"
                                         : "not plain CDR (its encapsulation is neither CDR_LE nor CDR_BE)");
  const Description& d = describe(type);
  if (!readStruct(d, d.type, r, dst, a)) return false;
  // DDS may pad the payload to four bytes
  if (r.pos < n && (n - r.pos >= 4 || std::any_of(b + r.pos, b + n, [](uint8_t c) { return c != 0; })))
    return r.fail(std::to_string(n - r.pos) + " bytes left over after the message");
  return true;
}

}  // namespace

std::optional<size_t> cdrDecodedSize(const msg::TypeInfo& type, const void* bytes, size_t n, std::string* err) {
  msg::Arena counter(nullptr, 0, type.size);
  if (!readAll(type, bytes, n, nullptr, counter, err)) return std::nullopt;
  return counter.used();
}

bool fromCdr(const msg::TypeInfo& type, const void* bytes, size_t n, void* out, size_t capacity, std::string* err) {
  if (capacity < type.size) {
    if (err) *err = "chunk too small";
    return false;
  }
  std::memset(out, 0, capacity);
  msg::Arena arena(out, capacity, type.size);
  return readAll(type, bytes, n, static_cast<char*>(out), arena, err);
}

std::string toCdr(const msg::TypeInfo& type, const void* chunk) {
  const Description& d = describe(type);
  Writer w;
  writeStruct(d, d.type, static_cast<const char*>(chunk), w);
  return w.take();
}

}  // namespace catsim::ros2
