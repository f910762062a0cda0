#include "msg_yaml.hpp"

#include <catsim/msg/arena.hpp>

#include <cstring>
#include <limits>
#include <set>

namespace catsim::core {

namespace {

template <class T>
void putInt(const Node& n, char* dst) {
  int64_t v = n.integer();
  if (v < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
      (v > 0 && static_cast<uint64_t>(v) > static_cast<uint64_t>(std::numeric_limits<T>::max())))
    n.fail("value " + std::to_string(v) + " does not fit the field");
  if (dst) {
    T x = static_cast<T>(v);
    std::memcpy(dst, &x, sizeof x);
  }
}

void fillStruct(const msg::TypeInfo& t, const Node& n, char* dst, msg::Arena& a);

void fillValue(const msg::Field& f, const Node& n, char* dst, msg::Arena& a) {
  using msg::Kind;
  switch (f.kind) {
    case Kind::kStruct:
      fillStruct(*f.nested(), n, dst, a);
      return;
    case Kind::kBool: {
      bool b = n.boolean();
      if (dst) *reinterpret_cast<bool*>(dst) = b;
      return;
    }
    case Kind::kInt8:
      putInt<int8_t>(n, dst);
      return;
    case Kind::kUInt8:
      putInt<uint8_t>(n, dst);
      return;
    case Kind::kInt16:
      putInt<int16_t>(n, dst);
      return;
    case Kind::kUInt16:
      putInt<uint16_t>(n, dst);
      return;
    case Kind::kInt32:
      putInt<int32_t>(n, dst);
      return;
    case Kind::kUInt32:
      putInt<uint32_t>(n, dst);
      return;
    case Kind::kInt64:
      putInt<int64_t>(n, dst);
      return;
    case Kind::kUInt64:
      putInt<uint64_t>(n, dst);
      return;
    case Kind::kFloat32: {
      float v = static_cast<float>(n.num());
      if (dst) std::memcpy(dst, &v, 4);
      return;
    }
    case Kind::kFloat64: {
      double v = n.num();
      if (dst) std::memcpy(dst, &v, 8);
      return;
    }
    case Kind::kTime:
    case Kind::kDuration: {
      // {secs: s, nsecs: ns} or a number of seconds
      int64_t s = 0, ns = 0;
      if (n.node.IsMap()) {
        n.expectMap({"secs", "nsecs"});
        if (n.has("secs")) s = n["secs"].integer();
        if (n.has("nsecs")) ns = n["nsecs"].integer();
      } else {
        double v = n.num();
        s = static_cast<int64_t>(v);
        ns = static_cast<int64_t>((v - static_cast<double>(s)) * 1e9 + 0.5);
      }
      if (dst) {
        uint32_t w[2] = {static_cast<uint32_t>(s), static_cast<uint32_t>(ns)};
        std::memcpy(dst, w, 8);
      }
      return;
    }
    case Kind::kString: {
      std::string s = n.node.IsNull() ? "" : n.scalarText();
      if (s.size() > f.string_capacity - 1)
        n.fail("string of " + std::to_string(s.size()) + " characters exceeds the field's capacity of " +
               std::to_string(f.string_capacity - 1));
      if (dst) std::memcpy(dst, s.data(), s.size());
      return;
    }
    case Kind::kVarString: {
      std::string s = n.node.IsNull() ? "" : n.scalarText();
      void* room = a.alloc(s.size(), 1, 1);
      if (dst && !s.empty()) std::memcpy(room, s.data(), s.size());
      if (dst) reinterpret_cast<msg::VarString*>(dst)->bind(s.empty() ? dst : room, static_cast<uint32_t>(s.size()));
      return;
    }
  }
}

void fillStruct(const msg::TypeInfo& t, const Node& n, char* dst, msg::Arena& a) {
  if (n.node.IsNull()) return;
  std::set<std::string> names;
  for (auto& f : t.fields) names.insert(f.name);
  if (!n.node.IsMap()) n.fail(std::string("expected a map of the fields of ") + t.name);
  n.expectMap(names);
  for (auto& f : t.fields) {
    if (!n.has(f.name)) continue;
    Node v = n[f.name];
    char* p = dst ? dst + f.offset : nullptr;
    if (f.var_array || f.fixed_count) {
      v.expectList();
      size_t count = v.node.size();
      if (f.fixed_count && count != f.fixed_count)
        v.fail("expected " + std::to_string(f.fixed_count) + " values, got " + std::to_string(count));
      char* elems = p;
      if (f.var_array) {
        size_t align = f.kind == msg::Kind::kStruct ? f.nested()->align : std::min<size_t>(f.elem_size, 8);
        elems = static_cast<char*>(a.alloc(count, f.elem_size, std::max<size_t>(align, 1)));
        if (p) reinterpret_cast<msg::Array<char>*>(p)->bind(count ? elems : p, static_cast<uint32_t>(count));
      }
      for (size_t i = 0; i < count; ++i) fillValue(f, v.at(i), elems ? elems + i * f.elem_size : nullptr, a);
    } else {
      fillValue(f, v, p, a);
    }
  }
}

}  // namespace

std::vector<uint64_t> messageFromYaml(const msg::TypeInfo& t, const Node& n, size_t* size) {
  msg::Arena counter(nullptr, 0, t.size);
  fillStruct(t, n, nullptr, counter);
  size_t bytes = counter.used();
  std::vector<uint64_t> out((bytes + 7) / 8 + 1, 0);
  msg::Arena arena(out.data(), out.size() * 8, t.size);
  fillStruct(t, n, reinterpret_cast<char*>(out.data()), arena);
  if (size) *size = bytes;
  return out;
}

}  // namespace catsim::core
