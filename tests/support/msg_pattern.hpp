// Test support: fills any message type with a deterministic pattern, through
// its descriptor alone (every field distinct, every variable array 2 long, or as asked).
#pragma once

#include <catsim/msg/text.hpp>
#include <catsim/msg/wire.hpp>

#include <cstring>
#include <vector>

namespace catsim::test {

/// how a pattern fills a message
struct Pattern {
  uint32_t array_len{2};        ///< the length of every variable array
  bool awkward_strings{false};  ///< strings with quotes, commas, line breaks, non-ASCII, long ones, empty ones
  mutable uint32_t strings{0};  ///< strings made so far (the awkward ones take turns)
};

namespace detail {
inline void patternStruct(const msg::TypeInfo& t, char* dst, msg::Arena& a, uint32_t& n, const Pattern& pt);

/// the n-th awkward string: what CSV quoting, Python's repr and YAML's escapes must get right
inline std::string awkward(uint32_t v) {
  switch (v % 5) {
    case 0:
      return "";
    case 1:
      return "it's, a \"quote\"\n\tand a tab " + std::to_string(v);
    case 2:
      return "caf\xc3\xa9 \\ back'slash " + std::to_string(v);
    case 3:
      return "a name long enough that a YAML emitter folds it at a space, past eighty columns, " + std::to_string(v) +
             " and again at the next space after a hundred and sixty columns, \\ escaped";
    default:
      return "plain" + std::to_string(v);
  }
}

inline void patternValue(const msg::Field& f, char* dst, msg::Arena& a, uint32_t& n, const Pattern& pt) {
  using msg::Kind;
  uint32_t v = ++n;
  auto put = [&](auto x) {
    if (dst) std::memcpy(dst, &x, sizeof x);
  };
  switch (f.kind) {
    case Kind::kStruct:
      patternStruct(*f.nested(), dst, a, n, pt);
      return;
    case Kind::kBool:
      put(static_cast<bool>(v & 1));
      return;
    case Kind::kInt8:
      put(static_cast<int8_t>(-static_cast<int>(v % 100)));
      return;
    case Kind::kUInt8:
      put(static_cast<uint8_t>(v % 250));
      return;
    case Kind::kInt16:
      put(static_cast<int16_t>(-static_cast<int>(v)));
      return;
    case Kind::kUInt16:
      put(static_cast<uint16_t>(v));
      return;
    case Kind::kInt32:
      put(-static_cast<int32_t>(v) * 1000);
      return;
    case Kind::kUInt32:
      put(v * 1001u);
      return;
    case Kind::kInt64:
      put(-static_cast<int64_t>(v) * 100000000000LL);
      return;
    case Kind::kUInt64:
      put(static_cast<uint64_t>(v) * 100000000000ULL);
      return;
    case Kind::kFloat32:
      put(static_cast<float>(v) * 0.25f + 0.1f);
      return;
    case Kind::kFloat64:
      put(static_cast<double>(v) * 1.5 + 0.1);
      return;
    case Kind::kTime:
      put(msg::Time{v, v * 1000});
      return;
    case Kind::kDuration:
      put(msg::Duration{-static_cast<int32_t>(v), static_cast<int32_t>(v)});
      return;
    case Kind::kString: {
      std::string s =
          pt.awkward_strings ? awkward(pt.strings++).substr(0, f.string_capacity - 1) : "s" + std::to_string(v);
      if (dst) std::memcpy(dst, s.data(), s.size());
      return;
    }
    case Kind::kVarString: {
      std::string s = pt.awkward_strings ? awkward(pt.strings++) : "text " + std::to_string(v) + " \"quoted\"";
      if (s.empty()) return;  // an empty VarString: size 0, nothing stored
      void* room = a.alloc(s.size(), 1, 1);
      if (dst) {
        std::memcpy(room, s.data(), s.size());
        reinterpret_cast<msg::VarString*>(dst)->bind(room, static_cast<uint32_t>(s.size()));
      }
      return;
    }
  }
}

inline void patternStruct(const msg::TypeInfo& t, char* dst, msg::Arena& a, uint32_t& n, const Pattern& pt) {
  const uint32_t len = pt.array_len;
  for (const msg::Field& f : t.fields) {
    char* p = dst ? dst + f.offset : nullptr;
    if (f.var_array) {
      size_t align = f.kind == msg::Kind::kStruct ? f.nested()->align : std::min<size_t>(f.elem_size, 8);
      char* e = len ? static_cast<char*>(a.alloc(len, f.elem_size, std::max<size_t>(align, 1))) : nullptr;
      if (p && e) reinterpret_cast<msg::Array<char>*>(p)->bind(e, len);
      for (uint32_t i = 0; i < len; ++i) patternValue(f, e ? e + size_t{i} * f.elem_size : nullptr, a, n, pt);
    } else if (f.fixed_count) {
      for (uint32_t i = 0; i < f.fixed_count; ++i) patternValue(f, p ? p + i * f.elem_size : nullptr, a, n, pt);
    } else {
      patternValue(f, p, a, n, pt);
    }
  }
}
}  // namespace detail

/// a pattern-filled message of type t, in chunk layout; `size` gets its byte count
inline std::vector<uint64_t> patternMessage(const msg::TypeInfo& t, size_t* size, const Pattern& pt = {}) {
  uint32_t n = 0;
  msg::Arena counter(nullptr, 0, t.size);
  pt.strings = 0;
  detail::patternStruct(t, nullptr, counter, n, pt);
  std::vector<uint64_t> buf(counter.used() / 8 + 2, 0);
  n = 0;
  pt.strings = 0;  // the same strings again, now stored
  msg::Arena arena(buf.data(), buf.size() * 8, t.size);
  detail::patternStruct(t, reinterpret_cast<char*>(buf.data()), arena, n, pt);
  *size = counter.used();
  return buf;
}

}  // namespace catsim::test
