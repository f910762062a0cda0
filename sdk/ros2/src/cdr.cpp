#include <catsim/ros2/types.hpp>

#include <catsim/error.hpp>
#include <catsim/msg/walk.hpp>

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

void writeStruct(const Description& d, const TypeDescription& td, const char* base, Writer& w) {
  for (const Field& f : td.fields) {
    msg::FieldElems e = msg::elementsOf(*f.from, base);
    if (f.from->var_array) w.put<uint32_t>(e.count);
    for (uint32_t i = 0; i < e.count; ++i) writeValue(d, f, e.at(i), w);
  }
}

}  // namespace

std::string toCdr(const msg::TypeInfo& type, const void* chunk) {
  const Description& d = describe(type);
  Writer w;
  writeStruct(d, d.type, static_cast<const char*>(chunk), w);
  return w.take();
}

}  // namespace catsim::ros2
