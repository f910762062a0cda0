// catsim message building blocks: fixed-layout strings, self-relative arrays
// and the runtime type descriptors that let any tool decode any channel.
//
// A message lives in one shared-memory chunk: a fixed struct followed by the
// elements of its variable arrays. An `Array<T>` stores its element count and
// the byte offset of its first element *relative to the Array itself*, so the
// same chunk reads correctly in every process that maps it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>

namespace catsim::msg {

/// ROS `time`: seconds and nanoseconds since the epoch of the clock (sim time).
struct Time {
  uint32_t sec{0};
  uint32_t nsec{0};
  /// time from integer nanoseconds (negative values clamp to zero)
  static constexpr Time fromNs(int64_t ns) {
    if (ns < 0) ns = 0;
    return Time{static_cast<uint32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000)};
  }
  [[nodiscard]] constexpr int64_t toNs() const { return int64_t{sec} * 1000000000 + nsec; }
  [[nodiscard]] constexpr double toSec() const { return static_cast<double>(sec) + nsec * 1e-9; }
};

/// ROS `duration`: signed seconds and nanoseconds.
struct Duration {
  int32_t sec{0};
  int32_t nsec{0};
};

/// A string of at most N-1 bytes stored inline (zero copy, NUL-terminated).
template <size_t N>
struct String {
  static_assert(N >= 2, "a String needs room for at least one byte and NUL");
  char data_[N]{};

  static constexpr size_t capacity() { return N - 1; }
  /// copies `s`; returns false (and stores nothing) when it does not fit
  bool assign(std::string_view s) {
    if (s.size() > capacity()) return false;
    std::memcpy(data_, s.data(), s.size());
    data_[s.size()] = '\0';
    return true;
  }
  [[nodiscard]] std::string_view view() const { return std::string_view(data_, ::strnlen(data_, N)); }
  [[nodiscard]] const char* c_str() const { return data_; }
};

/// A variable-length array whose elements follow the message in the same chunk.
/// Elements are allocated with `Loan<T>::alloc` (see catsim/channel.hpp) or
/// `msg::Arena` before publishing; a received Array is read-only.
template <class T>
struct Array {
  static_assert(std::is_trivially_copyable_v<T>, "array elements must be trivially copyable");
  uint32_t size_{0};
  int32_t offset_{0};  // bytes from `this` to the first element

  [[nodiscard]] uint32_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  T* data() { return size_ ? reinterpret_cast<T*>(reinterpret_cast<char*>(this) + offset_) : nullptr; }
  const T* data() const {
    return size_ ? reinterpret_cast<const T*>(reinterpret_cast<const char*>(this) + offset_) : nullptr;
  }
  T& operator[](size_t i) { return data()[i]; }
  const T& operator[](size_t i) const { return data()[i]; }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  /// points this array at `n` elements stored at `where` (inside the same chunk)
  void bind(void* where, uint32_t n) {
    size_ = n;
    offset_ = static_cast<int32_t>(reinterpret_cast<char*>(where) - reinterpret_cast<char*>(this));
  }
};

/// A variable-length string stored after the message (ROS `string` without a cap).
struct VarString {
  uint32_t size_{0};
  int32_t offset_{0};
  [[nodiscard]] std::string_view view() const {
    return size_ ? std::string_view(reinterpret_cast<const char*>(this) + offset_, size_) : std::string_view{};
  }
  void bind(void* where, uint32_t n) {
    size_ = n;
    offset_ = static_cast<int32_t>(reinterpret_cast<char*>(where) - reinterpret_cast<char*>(this));
  }
};

/// The kind of one field, as the generic codec sees it.
enum class Kind : uint8_t {
  kBool,
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kInt64,
  kUInt64,
  kFloat32,
  kFloat64,
  kString,     // String<N>, inline
  kVarString,  // VarString, trailing bytes
  kTime,
  kDuration,
  kStruct,
};

struct TypeInfo;

/// One field of a message: where it is and how to read it.
struct Field {
  const char* name;
  Kind kind;
  uint32_t offset;              // bytes from the start of the enclosing struct
  uint32_t fixed_count;         // 0: scalar; N: fixed array T[N]
  bool var_array;               // Array<T>
  uint32_t elem_size;           // sizeof one element (or of the scalar)
  uint32_t string_capacity;     // kString: N of String<N>
  const TypeInfo* (*nested)();  // kStruct: the element type
};

/// Everything a tool needs to know about a message type, at run time.
struct TypeInfo {
  const char* name;        // ROS name, e.g. "geometry_msgs/Twist"
  const char* md5;         // ROS MD5 of the definition
  const char* definition;  // full ROS definition text (dependencies appended)
  uint32_t size;           // sizeof the fixed part
  uint32_t align;          // alignof the fixed part
  std::span<const Field> fields;
  /// true when the type has variable arrays (its chunk size depends on content)
  [[nodiscard]] bool isVariable() const;
};

/// Specialised for every message type by CATSIM_MSG_TYPE (see types.hpp).
template <class T>
struct Traits;

template <class T>
concept Message = requires {
  Traits<T>::info();
};

namespace detail {
template <class T>
struct IsString : std::false_type {};
template <size_t N>
struct IsString<String<N>> : std::true_type {
  static constexpr size_t kCap = N;
};
template <class T>
struct IsArray : std::false_type {};
template <class T>
struct IsArray<Array<T>> : std::true_type {
  using Elem = T;
};

template <class T>
constexpr Kind kindOf() {
  if constexpr (std::is_same_v<T, bool>)
    return Kind::kBool;
  else if constexpr (std::is_same_v<T, int8_t>)
    return Kind::kInt8;
  else if constexpr (std::is_same_v<T, uint8_t>)
    return Kind::kUInt8;
  else if constexpr (std::is_same_v<T, int16_t>)
    return Kind::kInt16;
  else if constexpr (std::is_same_v<T, uint16_t>)
    return Kind::kUInt16;
  else if constexpr (std::is_same_v<T, int32_t>)
    return Kind::kInt32;
  else if constexpr (std::is_same_v<T, uint32_t>)
    return Kind::kUInt32;
  else if constexpr (std::is_same_v<T, int64_t>)
    return Kind::kInt64;
  else if constexpr (std::is_same_v<T, uint64_t>)
    return Kind::kUInt64;
  else if constexpr (std::is_same_v<T, float>)
    return Kind::kFloat32;
  else if constexpr (std::is_same_v<T, double>)
    return Kind::kFloat64;
  else if constexpr (std::is_same_v<T, Time>)
    return Kind::kTime;
  else if constexpr (std::is_same_v<T, Duration>)
    return Kind::kDuration;
  else if constexpr (std::is_same_v<T, VarString>)
    return Kind::kVarString;
  else if constexpr (IsString<T>::value)
    return Kind::kString;
  else {
    static_assert(Message<T>, "field type is neither a ROS primitive nor a catsim message");
    return Kind::kStruct;
  }
}

template <class T>
constexpr const TypeInfo* (*nestedOf())() {
  if constexpr (kindOf<T>() == Kind::kStruct)
    return +[]() -> const TypeInfo* { return &Traits<T>::info(); };
  else
    return nullptr;
}

template <class T>
constexpr uint32_t capOf() {
  if constexpr (IsString<T>::value)
    return static_cast<uint32_t>(IsString<T>::kCap);
  else
    return 0;
}

/// builds the descriptor of a member of type M at `offset`
template <class M>
constexpr Field makeField(const char* name, size_t offset) {
  if constexpr (std::is_array_v<M>) {
    using E = std::remove_extent_t<M>;
    return Field{name,
                 kindOf<E>(),
                 static_cast<uint32_t>(offset),
                 static_cast<uint32_t>(std::extent_v<M>),
                 false,
                 sizeof(E),
                 capOf<E>(),
                 nestedOf<E>()};
  } else if constexpr (IsArray<M>::value) {
    using E = typename IsArray<M>::Elem;
    return Field{name, kindOf<E>(), static_cast<uint32_t>(offset), 0, true, sizeof(E), capOf<E>(), nestedOf<E>()};
  } else {
    return Field{name, kindOf<M>(), static_cast<uint32_t>(offset), 0, false, sizeof(M), capOf<M>(), nestedOf<M>()};
  }
}
}  // namespace detail

inline bool TypeInfo::isVariable() const {
  for (const Field& f : fields) {
    if (f.var_array || f.kind == Kind::kVarString) return true;
    if (f.kind == Kind::kStruct && f.nested()->isVariable()) return true;
  }
  return false;
}

}  // namespace catsim::msg

/// one field of a message struct, for CATSIM_MSG_TYPE
#define CATSIM_MSG_FIELD(Type, member) \
  ::catsim::msg::detail::makeField<decltype(Type::member)>(#member, offsetof(Type, member))

/// registers `Type` (a standard-layout struct) with its ROS name, MD5, definition and fields
#define CATSIM_MSG_TYPE(Type, RosName, Md5, Definition, ...)                                      \
  template <>                                                                                     \
  struct catsim::msg::Traits<Type> {                                                              \
    static const ::catsim::msg::TypeInfo& info() {                                                \
      static_assert(std::is_standard_layout_v<Type> && std::is_trivially_copyable_v<Type>,        \
                    "message types must be standard-layout and trivially copyable");              \
      static const ::catsim::msg::Field kFields[] = {__VA_ARGS__};                                \
      static const ::catsim::msg::TypeInfo kInfo{RosName,                                         \
                                                 Md5,                                             \
                                                 Definition,                                      \
                                                 static_cast<uint32_t>(sizeof(Type)),             \
                                                 static_cast<uint32_t>(alignof(Type)),            \
                                                 std::span<const ::catsim::msg::Field>(kFields)}; \
      return kInfo;                                                                               \
    }                                                                                             \
  }
